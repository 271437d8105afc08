include(GoogleTest)

# Test data: the shared scenes beside the checkout, overridable with RTGI_SCENES.
set(RTGI_DEFAULT_SCENES_DIR "${PROJECT_SOURCE_DIR}/../shared/scenes")

# The build's paths live in TestPaths.cpp alone (TestPaths.h says why). The programs' paths
# are generator expressions that need no target to exist yet; the tests that run a program
# depend on it themselves.
add_library(rtgi_test_paths STATIC common/TestPaths.cpp)
target_include_directories(rtgi_test_paths PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(rtgi_test_paths PRIVATE
  RTGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RTGI_DEFAULT_SCENES_DIR="${RTGI_DEFAULT_SCENES_DIR}"
  RTGI_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  RTGI_DEMO_PATH="$<TARGET_FILE:rtgi-demo>"
  RTGI_CONVERT_PATH="$<TARGET_FILE:rtgi-convert>"
  RTGI_TRADEOFF_PATH="$<TARGET_FILE:rtgi-tradeoff>")
rtgi_warnings(rtgi_test_paths)
add_library(rtgi_test_common INTERFACE)
target_include_directories(rtgi_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(rtgi_test_common INTERFACE rtgi_test_paths)

# rtgi_add_gtest(NAME SOURCES a.cpp b.cpp LIBS rtgi_model [LABELS render] [CHECK_LOGGED_ERRORS])
# One executable per area; every TEST becomes its own ctest entry. CHECK_LOGGED_ERRORS:
# every test fails on an error line in the engine log (tests/common/LoggedErrorCheck.h);
# binaries that render use it, so GL and validation errors fail whichever test made them.
function(rtgi_add_gtest name)
  cmake_parse_arguments(T "CHECK_LOGGED_ERRORS" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  if(T_CHECK_LOGGED_ERRORS)
    set(main rtgi_logged_error_main)
  else()
    set(main GTest::gtest_main)
  endif()
  target_link_libraries(${name} PRIVATE GTest::gtest ${main} rtgi_test_common ${T_LIBS})
  rtgi_warnings(${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
endfunction()

set(areas common core backend render model scene ao reference bvh app tradeoff md2 convert fuzz structure docs)
if(RTGI_BUILD_BENCHMARKS)
  list(APPEND areas bench)   # the smoke tests of rtgi-bench
endif()
foreach(area ${areas})
  add_subdirectory(${area})  # a missing area is a configure error, not a smaller suite
endforeach()
