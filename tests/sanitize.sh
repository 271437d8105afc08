#!/usr/bin/env bash
# The sanitizer part of `./run.sh test`: every CPU-side test binary under ASan + UBSan with
# leak detection, the threaded tests under ThreadSanitizer, then the fuzz smoke run.
#   tests/sanitize.sh BUILD_DIR [asan] [tsan] [fuzz]     (no part named: all three)
# ASan builds in BUILD_DIR, TSan in BUILD_DIR-tsan, the fuzzers in BUILD_DIR/fuzz-build; each
# builds only the targets its part runs (ccache shares what they have in common).
# Environment: JOBS (default: nproc), FUZZ_SECONDS (per harness, see fuzz/smoke.sh).
# Exit status: non-zero when any build, test or fuzz run fails or reports.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-sanitize}"
shift || true
parts=("$@")
((${#parts[@]})) || parts=(asan tsan fuzz)
jobs="${JOBS:-$(nproc 2>/dev/null || echo 2)}"
start=$SECONDS
say() { printf '[sanitize.sh %4ds] %s\n' "$((SECONDS - start))" "$*"; }
supp="$root/tests/sanitizers"
status=0

# configure DIR FLAGS...: a RelWithDebInfo build with tests and without benchmarks.
configure() {
  local dir="$1"
  shift
  cmake -S "$root" -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DRTGI_BUILD_BENCHMARKS=OFF \
    -DRTGI_BUILD_FUZZERS=OFF "$@" >"$dir.configure.log" 2>&1 ||
    { cat "$dir.configure.log"; say "configure of $dir FAILED"; return 1; }
}

# build DIR TARGETS...
build_targets() {
  local dir="$1"
  shift
  say "building $* in $dir with -j$jobs"
  cmake --build "$dir" --target "$@" -j "$jobs" >"$dir/build.log" 2>&1 ||
    { tail -n 60 "$dir/build.log"; say "build FAILED (full log: $dir/build.log)"; return 1; }
}

# run DIR BINARY [gtest filter]: one test binary, briefly reported.
run_binary() {
  local dir="$1" exe="$2" filter="${3:-*}" t0=$SECONDS
  if (cd "$dir" && "$dir/$exe" --gtest_brief=1 --gtest_filter="$filter" >"$dir/$(basename "$exe").log" 2>&1); then
    say "  $(basename "$exe") [$filter]: $(grep -E '^\[  PASSED  \]' "$dir/$(basename "$exe").log" | head -1) ($((SECONDS - t0)) s)"
  else
    tail -n 80 "$dir/$(basename "$exe").log"
    say "  $(basename "$exe") [$filter] FAILED (log: $dir/$(basename "$exe").log)"
    status=1
  fi
}

# Every test binary that needs no GL: core, model, scene, reference, bvh, convert (and the
# rtgi-convert it runs), image comparison, input scripts, the null backend's conformance
# cases, and the fuzz corpus replay.
asan_part() {
  configure "$build" -DRTGI_SANITIZE=ON || { status=1; return; }
  local replay=()
  mapfile -t replay < <(cmake --build "$build" --target help | sed -n 's/^\.\.\. \(rtgi_fuzz_replay_[a-z0-9_]*\).*/\1/p')
  build_targets "$build" rtgi_core_tests rtgi_model_tests rtgi_md2_loader_tests rtgi_technique_registry_tests rtgi_scene_tests rtgi_reference_tests \
    rtgi_bvh_tests rtgi_convert_tests rtgi-convert rtgi_image_compare_tests rtgi_input_script_tests rtgi_backend_tests \
    "${replay[@]}" || { status=1; return; }
  # Leaks are reported (detect_leaks=1); lsan.supp names the few that are not ours, each with its reason.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1"
  export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  say "ASan + UBSan + LeakSanitizer"
  run_binary "$build" tests/core/rtgi_core_tests
  run_binary "$build" tests/model/rtgi_model_tests
  run_binary "$build" tests/md2/rtgi_md2_loader_tests
  run_binary "$build" tests/ao/rtgi_technique_registry_tests
  run_binary "$build" tests/scene/rtgi_scene_tests
  run_binary "$build" tests/reference/rtgi_reference_tests
  run_binary "$build" tests/bvh/rtgi_bvh_tests
  run_binary "$build" tests/convert/rtgi_convert_tests
  run_binary "$build" tests/render/rtgi_image_compare_tests
  run_binary "$build" tests/app/rtgi_input_script_tests
  # The null backend's cases only: the GL instance of a case named for null handles
  # (Conformance.NullHandleIsReportedNotCrashed/gl) matched too, and with Mesa
  # 22.3.6-1+deb12u2 every GL context leaks 128 bytes inside eglInitialize, through JIT
  # frames LeakSanitizer's fast unwinder cannot name (so no suppression can match them).
  # The Vulkan instance of such a case runs apart, below. The Vulkan backend's CPU-only parts
  # run here: the GLSL preamble and #line rewriting, shaderc, and the SPIR-V location matching.
  run_binary "$build" tests/backend/rtgi_backend_tests \
    '*null*:*Null*:VulkanGlsl.*:VulkanShaderCompiler.*:SpirvInterface.*-*/gl:*/vulkan'
  # The Vulkan backend on lavapipe, with the validation layer on as in every test: ASan and
  # UBSan check every memory access, leak detection is off for this run. The validation layer
  # leaks on its own at vkDestroyInstance (6.8 KB directly, 1.5 MB held from it), and what
  # lavapipe still holds when the loader unloads it LeakSanitizer reports from an unknown
  # module, which no suppression can name (with lavapipe preloaded, so never unloaded, only
  # the layer's leaks and two 56-byte blocks allocated from LLVM's JIT code remain).
  ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" \
    run_binary "$build" tests/backend/rtgi_backend_tests '*/vulkan:Vulkan*'
  if ((${#replay[@]})); then
    if (cd "$build" && ctest -R '^fuzz\.replay\.' --output-on-failure >"$build/replay.log" 2>&1); then
      say "  fuzz corpus replay: $(grep -E 'tests passed' "$build/replay.log")"
    else
      tail -n 60 "$build/replay.log"
      say "  fuzz corpus replay FAILED"
      status=1
    fi
  fi
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS
}

# What runs threads: ParallelFor, the parallel OBJ and 3DS loaders, CLoader's worker, the
# reference ray tracer's workers and its cancel, and the demo's F9 worker (the demo built
# with TSan, driven by ReferenceKeyTest: its GL thread and the reference thread).
tsan_part() {
  local dir="$build-tsan"
  configure "$dir" -DRTGI_SANITIZE_THREAD=ON || { status=1; return; }
  build_targets "$dir" rtgi_core_tests rtgi_model_tests rtgi_reference_tests rtgi-demo rtgi_app_tests ||
    { status=1; return; }
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
  say "ThreadSanitizer"
  run_binary "$dir" tests/core/rtgi_core_tests 'ParallelFor*'
  run_binary "$dir" tests/model/rtgi_model_tests 'ObjParallel*:ThreeDsParallel*:Loader*:Normals*'
  run_binary "$dir" tests/reference/rtgi_reference_tests 'ReferenceImage.*:ReferenceAO.DeterministicPerSeed'
  run_binary "$dir" tests/app/rtgi_app_tests 'ReferenceKeyTest.*'
  unset TSAN_OPTIONS
}

fuzz_part() {
  say "fuzz smoke (clang, ASan + UBSan + libFuzzer) in $build/fuzz-build"
  # libFuzzer's leak check is on: the parsers must not leak on any input.
  ASAN_OPTIONS="detect_leaks=1" "$root/fuzz/smoke.sh" "$build/fuzz-build" || { say "fuzz smoke FAILED"; status=1; }
}

for part in "${parts[@]}"; do
  case "$part" in
    asan) asan_part ;;
    tsan) tsan_part ;;
    fuzz) fuzz_part ;;
    *) echo "usage: tests/sanitize.sh BUILD_DIR [asan] [tsan] [fuzz]" >&2; exit 2 ;;
  esac
done

if ((status == 0)); then say "all sanitizer checks passed (${parts[*]})"; else say "FAILURES (see above)"; fi
exit $status
