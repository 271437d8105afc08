#!/usr/bin/env bash
# The mutation run (./run.sh mutations [NAME...]): each entry of tests/mutations/*.txt breaks
# the code on purpose, in a scratch copy of the tree, and the tests it names must then fail.
# A mutation they do not catch "survived": the suite would have let that break land.
#
#   tests/mutations/mutate.sh [NAME...]     every entry, or only those named
#   tests/mutations/mutate.sh --check       only read the entries and check each applies
#
# How, and why this way:
#  - The scratch tree is $RTGI_MUTATION_DIR (default build-mutations/ beside the checkout's
#    build/): src/ a copy of the working tree (tracked and untracked files, not ignored ones),
#    src/build/ its Release build. The checkout itself is never touched, so an interrupted
#    run leaves nothing broken behind.
#  - Before any mutation every named test runs once on the unmutated copy and must pass: an
#    entry whose test fails anyway proves nothing.
#  - An entry whose text is not in its file exactly once is an error, not a skip: the code
#    moved on and the entry must follow it.
#  - Shaders are read at run time from the source tree, so a shader entry needs no build. Any
#    other entry rebuilds the executables its tests run (or the `build:` targets it names),
#    and again after the file is restored, so that no later entry runs a mutated binary.
#  - A mutation that does not build is an error: it tests the compiler, not the suite.
# Environment: RTGI_MUTATION_DIR, JOBS (default nproc), RTGI_SCENES (default ../shared/scenes),
# RTGI_MUTATION_ENTRIES (the folder of *.txt entries; default tests/mutations).
# Exit status: 0 when every mutation was caught, 1 when one survived or an entry is wrong.
set -uo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work="${RTGI_MUTATION_DIR:-$root/build-mutations}"
entries="${RTGI_MUTATION_ENTRIES:-$root/tests/mutations}"
check_only=0
if [[ "${1:-}" == --check ]]; then
  check_only=1
  shift
fi
src="$work/src"
# The build sits inside the copy as build/ does in the checkout: ccache hashes the paths
# relative to CCACHE_BASEDIR, so the same layout gives the checkout's objects back.
build="$src/build"
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
start=$SECONDS
say() { printf '[mutations %4ds] %s\n' "$((SECONDS - start))" "$*"; }
die() { say "ERROR: $*"; exit 1; }

export RTGI_SCENES="${RTGI_SCENES:-$(cd "$root/.." && pwd)/shared/scenes}"
# The scratch build shares the compiler cache with the checkout's builds (run.sh's settings).
export CCACHE_BASEDIR="$src" CCACHE_NOHASHDIR=1

# --- the entries --------------------------------------------------------------------------
# A block of "key: value" lines, blocks apart by a blank line, '#' lines are comments. In find
# and replace "\n" stands for a line break; every other character is itself.
names=() files=() finds=() replaces=() tests=() whys=() builds=() wheres=()

add_entry() {
  local where="$1" name="$2" file="$3" find="$4" replace="$5" test="$6" why="$7" targets="$8"
  [[ -z "$name$file$find$replace$test$why$targets" ]] && return 0
  local missing=()
  for key in name file find test why; do
    local v="${!key}"
    [[ -n "$v" ]] || missing+=("${key/name/mutation}")
  done
  ((${#missing[@]} == 0)) || die "$where: entry '${name:-?}' lacks ${missing[*]}"
  local n
  for n in "${names[@]}"; do [[ "$n" != "$name" ]] || die "$where: a second entry named '$name'"; done
  names+=("$name") files+=("$file") finds+=("$find") replaces+=("$replace") tests+=("$test")
  whys+=("$why") builds+=("$targets") wheres+=("$where")
}

parse_entries() {
  local list line key value at name file find replace test why targets
  for list in "$entries"/*.txt; do
    [[ -f "$list" ]] || continue
    local n=0
    name="" file="" find="" replace="" test="" why="" targets="" at=""
    while IFS= read -r line || [[ -n "$line" ]]; do
      ((++n))
      if [[ -z "${line//[[:space:]]/}" ]]; then
        add_entry "$at" "$name" "$file" "$find" "$replace" "$test" "$why" "$targets"
        name="" file="" find="" replace="" test="" why="" targets="" at=""
        continue
      fi
      [[ "$line" == \#* ]] && continue
      [[ "$line" == *:* ]] || die "${list#"$root"/}:$n: expected 'key: value', got: $line"
      key="${line%%:*}"
      value="${line#*:}"
      value="${value# }"
      [[ -n "$at" ]] || at="${list#"$root"/}:$n"
      case "$key" in
        mutation) name="$value" ;;
        file) file="$value" ;;
        find) find="${value//\\n/$'\n'}" ;;
        replace) replace="${value//\\n/$'\n'}" ;;
        test) test="$value" ;;
        why) why="$value" ;;
        build) targets="$value" ;;
        *) die "${list#"$root"/}:$n: unknown key '$key' (mutation, file, find, replace, test, why, build)" ;;
      esac
    done <"$list"
    add_entry "$at" "$name" "$file" "$find" "$replace" "$test" "$why" "$targets"
  done
}

# occurrences TEXT NEEDLE: how many times NEEDLE occurs in TEXT.
occurrences() {
  local text="$1" needle="$2" count=0
  while [[ "$text" == *"$needle"* ]]; do
    text="${text#*"$needle"}"
    ((++count))
  done
  echo "$count"
}

read_file() { IFS= read -r -d '' "$1" <"$2" || true; }

parse_entries
((${#names[@]})) || die "no entries in $entries/*.txt"

selected=()
if (($#)); then
  for want in "$@"; do
    found=""
    for i in "${!names[@]}"; do [[ "${names[$i]}" == "$want" ]] && selected+=("$i") && found=1; done
    [[ -n "$found" ]] || die "no entry named '$want'"
  done
else
  selected=("${!names[@]}")
fi

# Every selected entry applies to today's code, exactly once.
for i in "${selected[@]}"; do
  f="$root/${files[$i]}"
  [[ -f "$f" ]] || die "${wheres[$i]}: ${names[$i]}: no file ${files[$i]}"
  read_file text "$f"
  c="$(occurrences "$text" "${finds[$i]}")"
  [[ "$c" == 1 ]] || die "${wheres[$i]}: ${names[$i]}: its find text occurs $c times in ${files[$i]} (must be once)"
  [[ "${finds[$i]}" != "${replaces[$i]}" ]] || die "${wheres[$i]}: ${names[$i]}: find and replace are the same"
done
say "${#selected[@]} of ${#names[@]} entries apply to today's code"
((check_only)) && exit 0

# --- the scratch tree ---------------------------------------------------------------------
mkdir -p "$src" "$build"
# A run that was stopped mid-mutation left that file's object built from the mutation; the
# copy below restores the file with its old time, which make would take for "unchanged".
dirty="$work/mutated-file"
listed="$work/files.txt"
(cd "$root" && git ls-files -z --cached --others --exclude-standard --deduplicate |
  while IFS= read -r -d '' f; do [[ -e "$f" ]] && printf '%s\n' "$f"; done | sort) >"$listed"
(cd "$root" && tar --verbatim-files-from -T "$listed" -cf -) | tar -xf - -C "$src" || die "cannot copy the tree into $src"
# Files the tree no longer has go from the copy too (a glob of sources would still find them).
(cd "$src" && find . -path ./build -prune -o -type f -print | sed 's|^\./||' | sort) |
  comm -23 - "$listed" | (cd "$src" && xargs -r -d '\n' rm -f --)
if [[ -f "$dirty" ]]; then
  touch "$src/$(cat "$dirty")"
  rm -f "$dirty"
fi

if [[ ! -f "$build/CMakeCache.txt" ]]; then
  say "configuring the scratch build in $build"
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" 2>&1 ||
    { cat "$work/configure.log"; die "configure failed"; }
fi
say "building the scratch copy with -j$jobs (log: $work/build.log)"
cmake --build "$build" -j "$jobs" >"$work/build.log" 2>&1 || { tail -n 40 "$work/build.log"; die "the unmutated copy does not build"; }

# ctest's list: which executable runs each test ("N: Test command: EXE ..." then "Test #N: NAME").
# A parameterised gtest's name ends in "  # GetParam() = ..."; entries use the name before it.
catalogue="$work/tests.tsv"
(cd "$build" && ctest -N -V) 2>/dev/null | awk '
  /^[0-9]+: Test command: / { exe = $4 }
  /^ *Test +#[0-9]+: / { sub(/^ *Test +#[0-9]+: /, ""); sub(/  # GetParam\(\) = .*$/, ""); print $0 "\t" exe }' >"$catalogue"
[[ -s "$catalogue" ]] || die "ctest lists no tests in $build"

display=()
[[ -n "${DISPLAY:-}" ]] || ! command -v xvfb-run >/dev/null || display=(xvfb-run -a -s "-screen 0 1280x1024x24")

regex_of() {   # the ctest -R expression matching exactly these names
  local out="" t
  for t in "$@"; do out+="${out:+|}$(sed 's/[].*^$()+?{}|\\[]/\\&/g' <<<"$t")"; done
  echo "^($out)(  # GetParam\\(\\) = .*)?\$"
}

# run_tests LOG NAMES...: 0 when every named test passed.
run_tests() {
  local log="$1"
  shift
  (cd "$build" && RTGI_STRICT=1 "${display[@]}" ctest -R "$(regex_of "$@")" -j "$jobs" --timeout 300 \
    --no-tests=error --output-on-failure) >"$log" 2>&1
}

# targets_of NAMES...: the build targets of the executables that run these tests.
targets_of() {
  local t exe
  for t in "$@"; do
    exe="$(awk -F'\t' -v n="$t" '$1 == n { print $2 }' "$catalogue")"
    if [[ "$exe" == "$build/"* ]]; then basename "$exe"; else echo all; fi
  done | sort -u
}

# Each entry's tests by name; a name with '*' stands for every test it matches (Suite.*).
mapfile -t known < <(cut -f1 "$catalogue")
all_tests=() specs=()
for i in "${selected[@]}"; do
  read -r -a ts <<<"${tests[$i]}"
  names_of_entry=()
  for t in "${ts[@]}"; do
    matched=0
    for k in "${known[@]}"; do
      # shellcheck disable=SC2053 # the pattern is meant to match as a glob
      if [[ "$k" == $t ]]; then names_of_entry+=("$k"); matched=1; fi
    done
    ((matched)) || die "${wheres[$i]}: ${names[$i]}: ctest has no test '$t'"
  done
  specs[$i]="${tests[$i]}"
  tests[$i]="${names_of_entry[*]}"
  all_tests+=("${names_of_entry[@]}")
done
mapfile -t all_tests < <(printf '%s\n' "${all_tests[@]}" | sort -u)

say "the ${#all_tests[@]} named tests on the unmutated copy"
run_tests "$work/baseline.log" "${all_tests[@]}" ||
  { grep -E 'Failed|\*\*\*' "$work/baseline.log" | head -n 20; die "a named test fails without any mutation (log: $work/baseline.log)"; }

# --- the mutations ------------------------------------------------------------------------
caught=0 survived=() report="$work/report.txt"
: >"$report"
rebuild() {   # rebuild TARGETS...: quietly, 0 on success
  cmake --build "$build" -j "$jobs" --target "$@" >"$work/rebuild.log" 2>&1
}
for i in "${selected[@]}"; do
  name="${names[$i]}" rel="${files[$i]}" t0=$SECONDS
  f="$src/$rel"
  read -r -a ts <<<"${tests[$i]}"
  needs_build=1
  [[ "$rel" == shaders/* ]] && needs_build=0
  if [[ -n "${builds[$i]}" ]]; then read -r -a targets <<<"${builds[$i]}"; else mapfile -t targets < <(targets_of "${ts[@]}"); fi
  [[ " ${targets[*]} " == *" all "* ]] && targets=(all)

  cp "$f" "$work/original"
  read_file text "$f"
  echo "$rel" >"$dirty"
  printf '%s' "${text/"${finds[$i]}"/"${replaces[$i]}"}" >"$f"
  outcome=""
  if ((needs_build)) && ! rebuild "${targets[@]}"; then
    outcome="ERROR (does not build: $work/$name.build.log)"
    cp "$work/rebuild.log" "$work/$name.build.log"
  elif run_tests "$work/$name.log" "${ts[@]}"; then
    outcome="SURVIVED"
  else
    outcome="caught"
  fi
  # Restored with a new time, so make rebuilds it, and rebuilt now.
  cat "$work/original" >"$f"
  if ((needs_build)); then rebuild "${targets[@]}" || die "the restored copy does not build: $work/rebuild.log"; fi
  rm -f "$dirty"

  line="$(printf '%-9s %-44s %4ds  %s' "$outcome" "$name" "$((SECONDS - t0))" "${specs[$i]}")"
  echo "$line" >>"$report"
  say "$line"
  if [[ "$outcome" == caught ]]; then
    ((++caught))
  else
    survived+=("$name (${wheres[$i]}): ${whys[$i]} -- $outcome")
  fi
done

say "mutations: ${#selected[@]} run, $caught caught, ${#survived[@]} not caught (report: $report)"
if ((${#survived[@]})); then
  for s in "${survived[@]}"; do say "  not caught: $s"; done
  exit 1
fi
exit 0
