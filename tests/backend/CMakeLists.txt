rtgi_add_gtest(rtgi_backend_tests
  SOURCES conformance_test.cpp gl_backend_test.cpp
  LIBS rtgi_backends
  LABELS backend)
