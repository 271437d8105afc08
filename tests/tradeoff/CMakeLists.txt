# rtgi-tradeoff: the G-buffer -> reference pipeline on analytic views, and a smoke run of
# the whole sweep on one small Cornell-box view (well under a minute on two cores), and the
# command line (programs run as processes through tests/app/RunProgram), the plot's labels, the
# fitted defaults the code must hold, and the comparison with a baseline run.
find_package(nlohmann_json 3 REQUIRED)
rtgi_add_gtest(rtgi_tradeoff_tests
  SOURCES pipeline_test.cpp smoke_test.cpp backend_test.cpp command_line_test.cpp fitted_defaults_test.cpp plot_test.cpp view_set_test.cpp
          baseline_test.cpp ../app/RunProgram.cpp
  LIBS rtgi_tradeoff rtgi_app rtgi_backends nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
  LABELS tradeoff CHECK_LOGGED_ERRORS)
target_include_directories(rtgi_tradeoff_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../app)   # RunProgram.h
add_dependencies(rtgi_tradeoff_tests rtgi-tradeoff)
