# rtgi-bench: one Google Benchmark binary; every benchmarks/*.cpp file is part of it.
# Peers (assimp, tinyobjloader) are benchmark-only dependencies, linked here alone.
file(GLOB RTGI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rtgi-bench ${RTGI_BENCH_SOURCES})
target_link_libraries(rtgi-bench PRIVATE benchmark::benchmark rtgi_core)
# The build's paths, in one object only (BenchPaths.h says why).
set_property(SOURCE BenchPaths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  RTGI_DEFAULT_SCENES_DIR="${PROJECT_SOURCE_DIR}/../shared/scenes" RTGI_CONVERT_PATH="$<TARGET_FILE:rtgi-convert>")
rtgi_warnings(rtgi-bench)
# Each part of the engine that has benchmarks adds its libraries below.
include(${CMAKE_CURRENT_SOURCE_DIR}/loaders.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/frames.cmake)
install(TARGETS rtgi-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
include(${CMAKE_CURRENT_SOURCE_DIR}/reference.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/convert.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/md2.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/parallel.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/bvh.cmake)
