# rtgi_cli: what the programs' command lines share (ProgramOptions.h) over CLI11.
add_library(rtgi_cli ProgramOptions.cpp MachineLoad.cpp)
target_include_directories(rtgi_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_cli PUBLIC CLI11::CLI11)
rtgi_warnings(rtgi_cli)
