# Render tests: real GL contexts (EGL surfaceless in CI), golden images.
# (rtgi_image_compare comes from tests/common, added before this folder.)
rtgi_add_gtest(rtgi_context_tests SOURCES context_test.cpp
  LIBS rtgi_gl_context rtgi_gl_api rtgi_image_compare LABELS render)
rtgi_add_gtest(rtgi_image_compare_tests SOURCES image_compare_test.cpp
  LIBS rtgi_image_compare LABELS unit)
