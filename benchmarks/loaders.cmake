# Loader benchmarks: ours against assimp and tinyobjloader, in the same run.
target_link_libraries(rtgi-bench PRIVATE rtgi_model)
find_package(assimp CONFIG)
find_package(tinyobjloader CONFIG)
if(assimp_FOUND AND tinyobjloader_FOUND)
  target_link_libraries(rtgi-bench PRIVATE assimp::assimp tinyobjloader::tinyobjloader)
  target_compile_definitions(rtgi-bench PRIVATE RTGI_BENCH_PEERS=1)
endif()
