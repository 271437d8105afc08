# Tests of the programs as a user runs them (separate processes).
rtgi_add_gtest(rtgi_app_tests
  SOURCES demo_test.cpp RunProgram.cpp
  LIBS rtgi_image_compare
  LABELS app)
target_compile_definitions(rtgi_app_tests PRIVATE RTGI_DEMO_PATH="$<TARGET_FILE:rtgi-demo>")
add_dependencies(rtgi_app_tests rtgi-demo)
