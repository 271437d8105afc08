#!/usr/bin/env bash
# ASan + UBSan run of the CPU-only tests, then the fuzz smoke run. Part of `./run.sh test`.
#   tests/sanitize.sh BUILD_DIR        (e.g. build-sanitize; the fuzzers go to BUILD_DIR/fuzz-build)
# Environment: JOBS (default 2), FUZZ_SECONDS (per harness, default 15; 3 harnesses),
#   SKIP_FUZZ=1 to skip the fuzz part, SKIP_BACKEND=1 to skip the null-backend conformance run.
# Exit status: non-zero when any build, test or fuzz run fails.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-sanitize}"
jobs="${JOBS:-2}"
start=$SECONDS
say() { printf '[sanitize.sh %3ds] %s\n' "$((SECONDS - start))" "$*"; }

# detect_leaks=0: a 31-byte std::string allocated inside a system library (no rtgi frame in its
# stack) is reported at exit; the fuzzers below do check leaks in the loaders.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
status=0

say "configuring $build (RelWithDebInfo, RTGI_SANITIZE=ON, no benchmarks)"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRTGI_SANITIZE=ON \
  -DRTGI_BUILD_BENCHMARKS=OFF -DRTGI_BUILD_FUZZERS=OFF >"$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; say "configure FAILED"; exit 1; }

targets=(rtgi_model_tests)
[[ "${SKIP_BACKEND:-0}" == 1 ]] || targets+=(rtgi_backend_tests)
say "building ${targets[*]} with -j$jobs"
cmake --build "$build" --target "${targets[@]}" -j "$jobs" >"$build/build.log" 2>&1 ||
  { tail -n 60 "$build/build.log"; say "build FAILED (full log: $build/build.log)"; exit 1; }

say "running rtgi_model_tests under ASan+UBSan (ASAN_OPTIONS=$ASAN_OPTIONS)"
(cd "$build" && ./tests/model/rtgi_model_tests --gtest_brief=1) || { say "rtgi_model_tests FAILED"; status=1; }

if [[ "${SKIP_BACKEND:-0}" != 1 ]]; then
  say "running rtgi_backend_tests (null backend only) under ASan+UBSan"
  (cd "$build" && ./tests/backend/rtgi_backend_tests --gtest_brief=1 --gtest_filter='*null*:*Null*') ||
    { say "rtgi_backend_tests FAILED"; status=1; }
fi

if [[ "${SKIP_FUZZ:-0}" != 1 ]]; then
  export FUZZ_SECONDS="${FUZZ_SECONDS:-15}"
  say "fuzz smoke: 3 harnesses x ${FUZZ_SECONDS}s (clang, ASan+UBSan+libFuzzer) in $build/fuzz-build"
  # libFuzzer's leak check is on: the loaders must not leak on any input.
  ASAN_OPTIONS="detect_leaks=1" "$root/fuzz/smoke.sh" "$build/fuzz-build" || { say "fuzz smoke FAILED"; status=1; }
fi

if ((status == 0)); then say "all sanitizer checks passed"; else say "FAILURES (see above)"; fi
exit $status
