# Render tests: real GL contexts (EGL surfaceless in CI), golden images.
#
# rtgi_image_compare lives in tests/common; until tests/CMakeLists.txt adds that folder
# itself (before this one), pull it in here.
if(NOT TARGET rtgi_image_compare)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../common ${CMAKE_BINARY_DIR}/tests/common)
endif()

rtgi_add_gtest(rtgi_context_tests SOURCES context_test.cpp
  LIBS rtgi_gl_context rtgi_gl_api rtgi_image_compare LABELS render)
rtgi_add_gtest(rtgi_image_compare_tests SOURCES image_compare_test.cpp
  LIBS rtgi_image_compare LABELS unit)
