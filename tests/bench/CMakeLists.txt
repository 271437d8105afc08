# Smoke tests of rtgi-bench's frame benchmarks (benchmarks/bench_frames.cpp), so the
# harness cannot rot: one tiny Google Benchmark case on the built-in Park scene, and the
# --thesis-table report in a quick variant (2 frames at 64x64, no scaling or extra tables;
# its --write is passed --allow-load on a machine made busy, so the override is tested too).
# run_bench.sh passes on the bench's exit code alone (plus proof that the case ran); without
# a GL device it skips, or fails under RTGI_STRICT=1.
set(run_bench ${CMAKE_CURRENT_SOURCE_DIR}/run_bench.sh)

add_test(NAME bench.frames.smoke
  COMMAND ${run_bench} "Frame/Smoke/" $<TARGET_FILE:rtgi-bench>
          --benchmark_filter=^Frame/Smoke/ --benchmark_min_time=0.01)
set_tests_properties(bench.frames.smoke PROPERTIES LABELS "bench" TIMEOUT 300 SKIP_RETURN_CODE 77)

add_test(NAME bench.thesis_table.quick
  COMMAND ${run_bench} "Figure 11, reproduced" $<TARGET_FILE:rtgi-bench>
          --thesis-table --frames 2 --size 64x64 --no-scaling --no-extra
          --write ${CMAKE_CURRENT_BINARY_DIR}/benchmarks-quick.md --allow-load)
set_tests_properties(bench.thesis_table.quick PROPERTIES LABELS "bench" TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "RTGI_QUIET_LOAD=-1")

# The --thesis-table command line (no GL device needed) and Google Benchmark's flags beside it.
add_test(NAME bench.thesis_table.command_line
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/thesis_table_cli.sh $<TARGET_FILE:rtgi-bench>)
set_tests_properties(bench.thesis_table.command_line PROPERTIES LABELS "bench" TIMEOUT 60)

# The mesh-order pair (MeshOrder/Sponza: the welded, reordered GPU mesh against the file's
# order, frame by frame in turn), a few frames, so the comparison the docs quote still runs.
add_test(NAME bench.meshorder.smoke
  COMMAND ${run_bench} "MeshOrder/Sponza" $<TARGET_FILE:rtgi-bench>
          --benchmark_filter=^MeshOrder/Sponza --benchmark_min_time=0.01)
set_tests_properties(bench.meshorder.smoke PROPERTIES LABELS "bench" TIMEOUT 300 SKIP_RETURN_CODE 77)
# The --culling-ab report (benchmarks/frames/CullingAB.cpp) in a quick variant: one round
# of one frame at 64x64 on the built-in Park, every configuration's row printed.
add_test(NAME bench.culling_ab.quick
  COMMAND ${run_bench} "| culled, near first |" $<TARGET_FILE:rtgi-bench>
          --culling-ab --scene park --rounds 1 --frames 1 --size 64x64)
set_tests_properties(bench.culling_ab.quick PROPERTIES LABELS "bench" TIMEOUT 300 SKIP_RETURN_CODE 77)
# --save and --before: one run's per-pass numbers beside another's, other cells refused.
add_test(NAME bench.thesis_table.before_after
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/before_after.sh $<TARGET_FILE:rtgi-bench> ${CMAKE_CURRENT_BINARY_DIR}/before-after)
set_tests_properties(bench.thesis_table.before_after PROPERTIES LABELS "bench" TIMEOUT 300 SKIP_RETURN_CODE 77)
# --backend-table (benchmarks/frames/BackendTable.cpp): Figure 11 on GL and Vulkan in one run.
add_test(NAME bench.backend_table.quick
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/backend_table.sh $<TARGET_FILE:rtgi-bench> ${CMAKE_CURRENT_BINARY_DIR}/backend-table)
set_tests_properties(bench.backend_table.quick PROPERTIES LABELS "bench" TIMEOUT 300)
