#!/usr/bin/env bash
# Runs one rtgi-bench smoke command for ctest; the bench's exit code is the result.
#   run_bench.sh EXPECT COMMAND...   EXPECT: text the output must contain (proof the case ran)
# Google Benchmark exits 0 even when a case ends in SkipWithError, so its "ERROR OCCURRED"
# line fails the test too. Without a GL device the test skips (exit 77, ctest's
# SKIP_RETURN_CODE) on a developer's machine and fails under RTGI_STRICT=1, as CI runs.
set -uo pipefail
expect="$1"
shift
out="$("$@" 2>&1)"
rc=$?
printf '%s\n' "$out"
if grep -q "no GL device" <<<"$out"; then
  if [[ -n "${RTGI_STRICT:-}" && "${RTGI_STRICT}" != 0 ]]; then
    echo "FAIL: RTGI_STRICT=1 and rtgi-bench found no GL device"
    exit 1
  fi
  echo "SKIP: rtgi-bench found no GL device"
  exit 77
fi
((rc == 0)) || { echo "FAIL: rtgi-bench exited with $rc"; exit 1; }
if grep -q "ERROR OCCURRED" <<<"$out"; then echo "FAIL: a benchmark case reported an error"; exit 1; fi
grep -qF -- "$expect" <<<"$out" || { echo "FAIL: the output never shows '$expect'"; exit 1; }
echo "PASS"
