# libFuzzer harnesses, one per parser (Harnesses.cmake). Configure with
#   -DRTGI_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# (fuzz/smoke.sh and fuzz/long.sh do this in their own build folder and run them).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RTGI_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
include(Harnesses.cmake)

# libFuzzer steers by the coverage of the code it reaches; the parsers live in the engine
# libraries, so those need the coverage instrumentation too, not only the harness files.
foreach(lib rtgi_core rtgi_model rtgi_render rtgi_scene rtgi_framegraph rtgi_ao rtgi_app rtgi_reference)
  target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
endforeach()

foreach(h ${RTGI_FUZZ_HARNESSES})
  add_executable(rtgi_fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(rtgi_fuzz_${h} PRIVATE ${RTGI_FUZZ_LIBS_${h}})
  rtgi_warnings(rtgi_fuzz_${h})
  target_compile_options(rtgi_fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(rtgi_fuzz_${h} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
