add_subdirectory(common)
add_subdirectory(null)
add_subdirectory(gl)
add_subdirectory(vulkan)   # the target rtgi_backend_vulkan exists where its packages were found

# One table of every backend built in: applications call rtgi::registerBuiltinBackends().
add_library(rtgi_backends BuiltinBackends.cpp)
target_include_directories(rtgi_backends PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rtgi_backends PUBLIC rtgi_render PRIVATE rtgi_backend_null rtgi_backend_gl)
target_compile_definitions(rtgi_backends PRIVATE RTGI_HAVE_GL_BACKEND=1)
if(TARGET rtgi_backend_vulkan)
  target_link_libraries(rtgi_backends PRIVATE rtgi_backend_vulkan)
  target_compile_definitions(rtgi_backends PRIVATE RTGI_HAVE_VULKAN_BACKEND=1)
endif()
rtgi_warnings(rtgi_backends)
