# rtgi-bench: one Google Benchmark binary; every benchmarks/*.cpp file is part of it.
# Peers (assimp, tinyobjloader) are benchmark-only dependencies, linked here alone.
file(GLOB RTGI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rtgi-bench ${RTGI_BENCH_SOURCES})
target_link_libraries(rtgi-bench PRIVATE benchmark::benchmark rtgi_core)
target_compile_definitions(rtgi-bench PRIVATE
  RTGI_DEFAULT_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes")
rtgi_warnings(rtgi-bench)
# Each part of the engine that has benchmarks adds its libraries below.
include(${CMAKE_CURRENT_SOURCE_DIR}/loaders.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/frames.cmake)
install(TARGETS rtgi-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(${CMAKE_CURRENT_SOURCE_DIR}/reference.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/convert.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/md2.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/parallel.cmake)
