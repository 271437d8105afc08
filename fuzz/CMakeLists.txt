# libFuzzer harnesses, one per format. Configure with
#   -DRTGI_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang
# (fuzz/smoke.sh does this in its own build folder and runs each for a while).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "RTGI_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++)")
endif()
foreach(fmt obj 3ds md2)
  add_executable(rtgi_fuzz_${fmt} fuzz_${fmt}.cpp)
  target_link_libraries(rtgi_fuzz_${fmt} PRIVATE rtgi_model)
  target_compile_options(rtgi_fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(rtgi_fuzz_${fmt} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
