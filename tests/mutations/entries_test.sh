#!/usr/bin/env bash
# The mutation list itself, without building anything: every entry of tests/mutations/
# applies to today's code exactly once (so a change that moved the text is seen in the test
# suite, before the mutation run), and entries that are wrong are refused, naming the file
# and line.
#   entries_test.sh SOURCE_DIR SCRATCH_DIR
set -uo pipefail
src="$1"
scratch="$2"
mutate="$src/tests/mutations/mutate.sh"
status=0
fail() { echo "FAIL: $*"; status=1; }

"$mutate" --check || fail "the committed entries do not all apply"

# refused ENTRY_TEXT EXPECTED: an entry file holding ENTRY_TEXT is refused with EXPECTED.
refused() {
  local dir="$scratch/entries" out
  rm -rf "$dir"
  mkdir -p "$dir"
  printf '%s\n' "$1" >"$dir/bad.txt"
  if out="$(RTGI_MUTATION_ENTRIES="$dir" "$mutate" --check 2>&1)"; then
    fail "accepted: $1"
  elif [[ "$out" != *"$2"* ]]; then
    fail "refused without '$2': $out"
  fi
}
good='file: engine/scene/CFBO.cpp
find: const LoadAction load = clear ? LoadAction::Clear : LoadAction::Load;
replace: const LoadAction load = LoadAction::Load;
test: CFBOPass.*
why: a test entry'
refused "mutation: absent
file: engine/scene/CFBO.cpp
find: no such text anywhere
replace: x
test: CFBOPass.*
why: w" "bad.txt:1: absent: its find text occurs 0 times in engine/scene/CFBO.cpp"
refused "mutation: twice
file: engine/scene/CFBO.cpp
find: desc_
replace: x
test: CFBOPass.*
why: w" "occurs"
refused "mutation: no-why
file: engine/scene/CFBO.cpp
find: x
test: CFBOPass.*" "bad.txt:1: entry 'no-why' lacks why"
refused "mutation: extra-key
$good
colour: red" "bad.txt:7: unknown key 'colour'"
refused "mutation: missing
file: engine/no/such/File.cpp
find: x
replace: y
test: A.B
why: w" "no file engine/no/such/File.cpp"
refused "mutation: same
$good

mutation: same
$good" "a second entry named 'same'"
refused "not an entry line" "bad.txt:1: expected 'key: value'"
[[ $status == 0 ]] && echo "PASS: the entries apply and bad ones are refused"
exit $status
