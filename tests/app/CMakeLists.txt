# Tests of the programs as a user runs them (separate processes).
rtgi_add_gtest(rtgi_app_tests
  SOURCES demo_test.cpp demo_formats_test.cpp interactive_test.cpp reference_key_test.cpp RunProgram.cpp
  LIBS rtgi_image_compare
  LABELS app)
target_compile_definitions(rtgi_app_tests PRIVATE RTGI_DEMO_PATH="$<TARGET_FILE:rtgi-demo>"
                                                  RTGI_CONVERT_PATH="$<TARGET_FILE:rtgi-convert>")
add_dependencies(rtgi_app_tests rtgi-demo rtgi-convert)

# The installer: `cmake --install` into a staging prefix, then the installed demo alone.
add_test(NAME InstalledDemoRunsHeadless
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/install-staging)
set_tests_properties(InstalledDemoRunsHeadless PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)

# The input script parser alone (no program, no GL).
rtgi_add_gtest(rtgi_input_script_tests SOURCES input_script_test.cpp LIBS rtgi_app)
