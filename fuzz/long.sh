#!/bin/sh
# Long fuzzing runs (./run.sh fuzz [SECONDS]): every harness for SECONDS (default 600),
# one after another on one core, in build-fuzz. The corpus each run grows is kept in
# build-fuzz/fuzz-corpus/<name> and the next run starts from it; the table at the end
# (also in build-fuzz/fuzz-summary.txt) gives executions, exec/s, coverage and corpus size.
#   fuzz/long.sh [SECONDS]          FUZZ_HARNESSES="obj md2" fuzz/long.sh 3600
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
FUZZ_SECONDS=${1:-600} FUZZ_KEEP=1 exec "$root/fuzz/smoke.sh" "${RTGI_FUZZ_BUILD_DIR:-$root/build-fuzz}"
