include(GoogleTest)

# Test data: the shared scenes beside the checkout, overridable with RTGI_SCENES.
set(RTGI_DEFAULT_SCENES_DIR "${PROJECT_SOURCE_DIR}/../shared/scenes")

add_library(rtgi_test_common INTERFACE)
target_include_directories(rtgi_test_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_compile_definitions(rtgi_test_common INTERFACE
  RTGI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  RTGI_DEFAULT_SCENES_DIR="${RTGI_DEFAULT_SCENES_DIR}"
  RTGI_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output")

# rtgi_add_gtest(NAME SOURCES a.cpp b.cpp LIBS rtgi_model [LABELS render])
# One executable per area; every TEST becomes its own ctest entry.
function(rtgi_add_gtest name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main rtgi_test_common ${T_LIBS})
  rtgi_warnings(${name})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120
    PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
endfunction()

foreach(area common core backend render model scene ao reference app tradeoff md2 convert bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
