# Every dependency comes from a Debian package (see packages.txt), found here once.
macro(rtgi_require)
  find_package(${ARGV} REQUIRED)
endmacro()
include(${CMAKE_CURRENT_LIST_DIR}/EngineDependencies.cmake)

# Only for the tests and benchmarks of this build, not for programs that use the engine.
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
# The command lines of this build's programs (apps/cli); the engine does not use it.
find_package(CLI11 CONFIG REQUIRED)
