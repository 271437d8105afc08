# The fuzz corpus replayed as ordinary tests: each harness of fuzz/Harnesses.cmake linked
# with fuzz/ReplayMain.cpp instead of libFuzzer, run over its committed corpus folder.
# A missing or empty folder fails the test (ReplayMain.cpp), as does any finding.
include(${PROJECT_SOURCE_DIR}/fuzz/Harnesses.cmake)
foreach(h ${RTGI_FUZZ_HARNESSES})
  set(target rtgi_fuzz_replay_${h})
  add_executable(${target} ${PROJECT_SOURCE_DIR}/fuzz/ReplayMain.cpp ${PROJECT_SOURCE_DIR}/fuzz/fuzz_${h}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/fuzz)
  target_link_libraries(${target} PRIVATE ${RTGI_FUZZ_LIBS_${h}})
  rtgi_warnings(${target})
  add_test(NAME fuzz.replay.${h} COMMAND ${target} ${PROJECT_SOURCE_DIR}/fuzz/corpus/${h})
  # Judged by the exit code alone: a pass regex would let a run that printed and then
  # failed pass.
  set_tests_properties(fuzz.replay.${h} PROPERTIES LABELS "unit;fuzz" TIMEOUT 300)
endforeach()
