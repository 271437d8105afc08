# Render tests: real GL contexts (EGL surfaceless in CI), golden images.
# (rtgi_image_compare comes from tests/common, added before this folder.)
rtgi_add_gtest(rtgi_context_tests SOURCES context_test.cpp
  LIBS rtgi_gl_context rtgi_gl_api rtgi_backend_gl rtgi_image_compare LABELS render CHECK_LOGGED_ERRORS)
rtgi_add_gtest(rtgi_image_compare_tests SOURCES image_compare_test.cpp
  LIBS rtgi_image_compare LABELS unit)
