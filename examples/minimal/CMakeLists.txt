# A program of another project that uses the installed engine:
#   cmake -S examples/minimal -B build-minimal -DCMAKE_PREFIX_PATH=<rtgi prefix>
#   cmake --build build-minimal && build-minimal/rtgi-minimal out.png
cmake_minimum_required(VERSION 3.20)
project(rtgi_minimal LANGUAGES C CXX)
find_package(rtgi CONFIG REQUIRED)
add_executable(rtgi-minimal main.cpp)
target_link_libraries(rtgi-minimal PRIVATE rtgi::rtgi)
