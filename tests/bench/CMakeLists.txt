# Smoke tests of rtgi-bench's frame benchmarks (benchmarks/bench_frames.cpp), so the
# harness cannot rot: one tiny Google Benchmark case on the built-in Park scene, and the
# --thesis-table report in a quick variant (2 frames at 64x64, no scaling or extra tables).
# Both need a GL device (EGL); without one they report "no GL device" and are skipped.
if(NOT TARGET rtgi-bench)
  return()
endif()

add_test(NAME bench.frames.smoke
  COMMAND rtgi-bench --benchmark_filter=^Frame/Smoke/ --benchmark_min_time=0.01)
set_tests_properties(bench.frames.smoke PROPERTIES
  LABELS "bench" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "median_ms="
  SKIP_REGULAR_EXPRESSION "no GL device")

add_test(NAME bench.thesis_table.quick
  COMMAND rtgi-bench --thesis-table --frames 2 --size 64x64 --no-scaling --no-extra
          --write ${CMAKE_CURRENT_BINARY_DIR}/benchmarks-quick.md)
set_tests_properties(bench.thesis_table.quick PROPERTIES
  LABELS "bench" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "Figure 11, reproduced"
  SKIP_REGULAR_EXPRESSION "no GL device")
