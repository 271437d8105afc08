include(api.cmake)
add_subdirectory(context)

# The OpenGL driver behind the backend interface, and its registration as "gl".
add_library(rtgi_backend_gl
  GLBackend.cpp
  GLDriver.cpp
  GLDebug.cpp
  GLFramebufferCache.cpp
  GlfwInput.cpp
  CGLSLShader.cpp
  CGLSLProgram.cpp
  CGLTexture.cpp
)
target_link_libraries(rtgi_backend_gl PUBLIC rtgi_render rtgi_gl_api rtgi_gl_context PRIVATE glfw rtgi_backend_common)
rtgi_warnings(rtgi_backend_gl)
