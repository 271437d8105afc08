#!/usr/bin/env bash
# rtgi-bench --thesis-table's before/after tables: --save writes the per-pass numbers, a
# later run with --before prints them beside its own with the ratio, and a --before file
# of other cells or another frame size is refused with a message naming the file and the
# place. Quick runs (2 frames at 64x64). Without a GL device: skip (77), or fail under
# RTGI_STRICT=1.
#   before_after.sh RTGI_BENCH WORKDIR
set -uo pipefail
bench="$1"
dir="$2"
mkdir -p "$dir"
fail() { echo "FAIL: $*"; exit 1; }
quick=(--thesis-table --frames 2 --size 64x64 --no-scaling --no-extra)

out="$("$bench" "${quick[@]}" --save "$dir/before.json" 2>&1)"
rc=$?
if grep -q "no GL device" <<<"$out"; then
  [[ -n "${RTGI_STRICT:-}" && "${RTGI_STRICT}" != 0 ]] && fail "RTGI_STRICT=1 and rtgi-bench found no GL device"
  echo "SKIP: rtgi-bench found no GL device"
  exit 77
fi
((rc == 0)) || fail "--save exited with $rc: $out"
grep -q '"thesis-radius"' "$dir/before.json" || fail "--save wrote no thesis-radius cells"
grep -q '"diagonal-3"' "$dir/before.json" || fail "--save wrote no 3 % cells"

out="$("$bench" "${quick[@]}" --before "$dir/before.json" 2>&1)"
rc=$?
((rc == 0)) || fail "--before exited with $rc: $out"
grep -q "← was [0-9.]*, [0-9.]*x" <<<"$out" || fail "--before printed no earlier values and ratios: $out"

expect_refused() {  # FILE PLACE ARGS...: exit 1, the message names FILE: PLACE
  local file="$1" place="$2"
  shift 2
  local out rc
  out="$("$bench" "${quick[@]}" "$@" --before "$file" 2>&1)"
  rc=$?
  ((rc == 1)) || fail "--before $file exited with $rc, not 1: $out"
  grep -qF -- "$file: $place" <<<"$out" || fail "--before $file: the message does not name '$file: $place': $out"
}
sed 's/"Park"/"Bark"/' "$dir/before.json" >"$dir/other-scene.json"
expect_refused "$dir/other-scene.json" "/cells/0"
sed '0,/"16"/s//"17"/' "$dir/before.json" >"$dir/other-config.json"
expect_refused "$dir/other-config.json" "/cells/1"
expect_refused "$dir/before.json" "/size" --size 32x32
echo PASS
