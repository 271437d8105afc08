#!/usr/bin/env bash
# rtgi-bench --backend-table in a quick variant (one round of one frame at 64x64): both
# backends measured in one run, every Figure 11 cell a row with numbers for each and their
# ratios, the file --out names written; an unknown backend is refused, naming it.
#   backend_table.sh RTGI-BENCH OUT-DIR
set -uo pipefail
bench="$1" dir="$2"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }

out="$("$bench" --backend-table --backends gl,nosuch --frames 1 --rounds 1 --size 16x16 2>&1)"
rc=$?
((rc == 1)) || fail "an unknown backend exited $rc, not 1: $out"
grep -q "backend nosuch" <<<"$out" || fail "the refusal does not name the backend: $out"

rm -f "$dir/backends.md"
"$bench" --backend-table --backends gl,vulkan --frames 1 --rounds 1 --size 64x64 --out "$dir/backends.md" >"$dir/stdout.md" 2>"$dir/stderr.txt" ||
  fail "the run failed: $(tail -5 "$dir/stderr.txt")"
cmp -s "$dir/backends.md" "$dir/stdout.md" || fail "--out differs from what was printed"
# Each rig is its own backend's device: GL names an OpenGL version, Vulkan its API version.
grep -qE "gl: [^;]*(Core Profile|OpenGL)" "$dir/backends.md" || fail "the GL device is not named"
grep -qE "vulkan: [^;]*Vulkan 1\." "$dir/backends.md" || fail "the Vulkan device is not named, or the rig is not on Vulkan"
# Park is built in code: its eight rows (four columns, two radii) are always there, with
# eight numeric cells each (two backends' frame and CPU ms, two ratios).
rows="$(grep -c '^| Park |' "$dir/backends.md")"
((rows == 8)) || fail "$rows Park rows, not 8"
bad="$(grep '^| Park |' "$dir/backends.md" | awk -F'|' '{ n = 0; for (i = 4; i < NF; ++i) if ($i ~ /^ *[0-9]+\.[0-9]+/) ++n; if (n != 6) print }')"
[[ -z "$bad" ]] || fail "rows without their numbers: $bad"
if [[ -n "${RTGI_STRICT:-}" && "${RTGI_STRICT}" != 0 ]]; then
  for scene in "Sponza Atrium" Sibenik; do
    ((  $(grep -c "^| $scene |" "$dir/backends.md") == 8 )) || fail "$scene's rows are missing under RTGI_STRICT=1"
  done
fi
echo PASS
