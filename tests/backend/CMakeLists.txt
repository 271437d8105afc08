set(sources BackendShaders.cpp conformance_test.cpp render_pass_test.cpp real_backend_test.cpp
  logged_error_check_test.cpp validate_desc_test.cpp storage_compute_test.cpp)
set(libs rtgi_backends rtgi_gl_api)
# What only the Vulkan backend has (its instance, compiler and SPIR-V linking), where it is built.
if(TARGET rtgi_backend_vulkan)
  list(APPEND sources vulkan_backend_test.cpp vulkan_shader_test.cpp)
  list(APPEND libs rtgi_backend_vulkan)
endif()
rtgi_add_gtest(rtgi_backend_tests
  SOURCES ${sources}
  LIBS ${libs}
  LABELS backend CHECK_LOGGED_ERRORS)
