# rtgi_gl_context: where a GL context comes from (EGL, OSMesa, GLFW); see GLContextProvider.h.
add_library(rtgi_gl_context
  ContextFactory.cpp
  EglContext.cpp
  OsmesaContext.cpp
  GlfwContext.cpp)
target_include_directories(rtgi_gl_context PUBLIC ${PROJECT_SOURCE_DIR}/backends ${PROJECT_SOURCE_DIR}/engine)
target_link_libraries(rtgi_gl_context
  PUBLIC rtgi_core
  PRIVATE OpenGL::EGL PkgConfig::OSMESA glfw)
rtgi_warnings(rtgi_gl_context)
