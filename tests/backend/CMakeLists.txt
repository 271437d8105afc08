rtgi_add_gtest(rtgi_backend_tests
  SOURCES BackendShaders.cpp conformance_test.cpp render_pass_test.cpp gl_backend_test.cpp
    logged_error_check_test.cpp validate_desc_test.cpp
    storage_compute_test.cpp
  LIBS rtgi_backends rtgi_gl_api
  LABELS backend CHECK_LOGGED_ERRORS)
