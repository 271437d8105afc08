# Tests of the programs as a user runs them (separate processes).
rtgi_add_gtest(rtgi_app_tests
  SOURCES demo_test.cpp demo_formats_test.cpp interactive_test.cpp reference_key_test.cpp render_scale_test.cpp
          anisotropy_choice_test.cpp RunProgram.cpp
  LIBS rtgi_image_compare rtgi_demo_anisotropy
  LABELS app)
add_dependencies(rtgi_app_tests rtgi-demo rtgi-convert)

# The installer: `cmake --install` into a staging prefix, then the installed demo alone.
add_test(NAME InstalledDemoRunsHeadless
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-output/install-staging)
set_tests_properties(InstalledDemoRunsHeadless PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)

# The input script parser and the render scale's controller alone (no program, no GL).
rtgi_add_gtest(rtgi_input_script_tests SOURCES input_script_test.cpp dynamic_resolution_test.cpp LIBS rtgi_app)

# examples/minimal built against a fresh install, as another project builds it, and its
# picture checked (minimal_example_test.sh).
add_executable(rtgi-minimal-check minimal_example_check.cpp)
target_link_libraries(rtgi-minimal-check PRIVATE rtgi_app)
rtgi_warnings(rtgi-minimal-check)
add_test(NAME MinimalExampleAgainstInstall
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/minimal_example_test.sh ${CMAKE_BINARY_DIR}
    ${CMAKE_BINARY_DIR}/test-output/minimal-example $<TARGET_FILE:rtgi-minimal-check>)
set_tests_properties(MinimalExampleAgainstInstall PROPERTIES LABELS app SKIP_RETURN_CODE 77 TIMEOUT 300)
add_test(NAME EngineDocShowsMinimalExample
  COMMAND ${CMAKE_COMMAND} -DPAGE=${PROJECT_SOURCE_DIR}/docs/engine.md -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/minimal
    -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_example_test.cmake)
set_tests_properties(EngineDocShowsMinimalExample PROPERTIES LABELS app)
