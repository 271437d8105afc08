# rtgi-tradeoff: the G-buffer -> reference pipeline on analytic views, and a smoke run of
# the whole sweep on one small Cornell-box view (well under a minute on two cores).
find_package(nlohmann_json 3 REQUIRED)
rtgi_add_gtest(rtgi_tradeoff_tests
  SOURCES pipeline_test.cpp smoke_test.cpp
  LIBS rtgi_tradeoff rtgi_app rtgi_backends nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO
  LABELS tradeoff CHECK_LOGGED_ERRORS)
add_dependencies(rtgi_tradeoff_tests rtgi-tradeoff)
target_compile_definitions(rtgi_tradeoff_tests PRIVATE RTGI_TRADEOFF_EXE="$<TARGET_FILE:rtgi-tradeoff>")
