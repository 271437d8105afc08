#!/bin/sh
# Builds the fuzzers (clang, ASan+UBSan, libFuzzer) in their own build folder and runs each
# harness of Harnesses.cmake with its dictionary (dict/<name>.dict), starting from the
# committed corpus (corpus/<name>/). Exit non-zero when any harness finds something.
#   fuzz/smoke.sh [build-dir]                 (default build-fuzz)
# Environment:
#   FUZZ_SECONDS   time per harness (default 20); FUZZ_RUNS instead: executions per harness
#   FUZZ_HARNESSES the harnesses to run, space-separated (default: all)
#   FUZZ_KEEP=1    keep what the corpus grows to in <build-dir>/fuzz-corpus/<name> and start
#                  from it next time (long runs, fuzz/long.sh); else a fresh copy each run
#   FUZZ_MAX_LEN   longest input in bytes (default 16384)
# The source tree never changes: the corpus is copied into the build folder, and crash
# artifacts go to <build-dir>/fuzz-artifacts/<name>/. A finding's input belongs in
# corpus/<name>/ once the bug is fixed, so the replay tests (fuzz.replay.<name>) keep it.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build-fuzz}
mkdir -p "$build" && build=$(cd "$build" && pwd)  # absolute: the fuzzers run from inside it
seconds=${FUZZ_SECONDS:-20}
harnesses=${FUZZ_HARNESSES:-$(sed -n 's/^set(RTGI_FUZZ_HARNESSES \(.*\))$/\1/p' "$root/fuzz/Harnesses.cmake")}
[ -n "$harnesses" ] || { echo "smoke.sh: no harnesses listed in fuzz/Harnesses.cmake" >&2; exit 1; }

cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DRTGI_BUILD_FUZZERS=ON -DRTGI_BUILD_TESTS=OFF \
  -DRTGI_BUILD_BENCHMARKS=OFF -DRTGI_SANITIZE=ON >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; echo "smoke.sh: configure FAILED" >&2; exit 1; }
targets=""
for h in $harnesses; do targets="$targets rtgi_fuzz_$h"; done
# shellcheck disable=SC2086
cmake --build "$build" --target $targets -j "${JOBS:-2}"

if [ -n "${FUZZ_RUNS:-}" ]; then limit="-runs=$FUZZ_RUNS"; what="$FUZZ_RUNS runs"; else limit="-max_total_time=$seconds"; what="${seconds}s"; fi
status=0
summary="$build/fuzz-summary.txt"
printf '%-9s %10s %8s %7s %7s %7s  %s\n' harness execs exec/s cov ft corpus result >"$summary"
for h in $harnesses; do
  seeds="$root/fuzz/corpus/$h"
  [ -d "$seeds" ] && [ -n "$(ls -A "$seeds")" ] || { echo "smoke.sh: $seeds is missing or empty" >&2; status=1; continue; }
  corpus="$build/fuzz-corpus/$h"
  if [ "${FUZZ_KEEP:-0}" != 1 ]; then rm -rf "$corpus"; fi
  mkdir -p "$corpus" "$build/fuzz-artifacts/$h"
  cp "$seeds"/* "$corpus/"
  log="$build/fuzz-$h.log"
  echo "fuzzing $h for $what (corpus $corpus, dictionary fuzz/dict/$h.dict)"
  result=ok
  if ! (cd "$build" && "$build/fuzz/rtgi_fuzz_$h" "$limit" -dict="$root/fuzz/dict/$h.dict" \
      -max_len="${FUZZ_MAX_LEN:-16384}" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
      -artifact_prefix="$build/fuzz-artifacts/$h/" "$corpus") >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzzing $h FAILED (log: $log, input: $build/fuzz-artifacts/$h/)"
    result=FAILED
    status=1
  fi
  # The last status line has coverage (cov), features (ft) and the corpus size (corp: N/...).
  done_line=$(grep -E '^#[0-9]+[[:space:]]+(DONE|pulse|NEW|REDUCE|INITED)' "$log" | tail -n 1)
  cov=$(echo "$done_line" | sed -n 's/.* cov: \([0-9]*\).*/\1/p')
  ft=$(echo "$done_line" | sed -n 's/.* ft: \([0-9]*\).*/\1/p')
  corp=$(echo "$done_line" | sed -n 's/.* corp: \([0-9]*\).*/\1/p')
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  printf '%-9s %10s %8s %7s %7s %7s  %s\n' "$h" "${execs:--}" "${rate:--}" "${cov:--}" "${ft:--}" "${corp:--}" "$result" >>"$summary"
done
cat "$summary"
exit $status
