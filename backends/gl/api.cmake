# rtgi_gl_api: the GL function table (see GLApi.h). Included by backends/gl/CMakeLists.txt.
#
# GLApiGenerated.{h,cpp} come from glew.h at build time (gen_gl_api.cmake), so they follow
# whatever GLEW the machine has and regenerate when glew.h or the script changes.
find_path(RTGI_GLEW_HEADER_DIR GL/glew.h HINTS ${GLEW_INCLUDE_DIRS} REQUIRED)
set(RTGI_GL_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_command(
  OUTPUT ${RTGI_GL_GENERATED_DIR}/gl/GLApiGenerated.h ${RTGI_GL_GENERATED_DIR}/gl/GLApiGenerated.cpp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${RTGI_GL_GENERATED_DIR}/gl
  COMMAND ${CMAKE_COMMAND}
    -DGLEW_HEADER=${RTGI_GLEW_HEADER_DIR}/GL/glew.h
    -DOUT_HEADER=${RTGI_GL_GENERATED_DIR}/gl/GLApiGenerated.h
    -DOUT_SOURCE=${RTGI_GL_GENERATED_DIR}/gl/GLApiGenerated.cpp
    -P ${CMAKE_CURRENT_LIST_DIR}/gen_gl_api.cmake
  DEPENDS ${CMAKE_CURRENT_LIST_DIR}/gen_gl_api.cmake ${RTGI_GLEW_HEADER_DIR}/GL/glew.h
  COMMENT "Generating the GL function table from GL/glew.h"
  VERBATIM)

add_library(rtgi_gl_api
  ${CMAKE_CURRENT_LIST_DIR}/GLFunctions.cpp
  ${RTGI_GL_GENERATED_DIR}/gl/GLApiGenerated.cpp
  ${RTGI_GL_GENERATED_DIR}/gl/GLApiGenerated.h)
target_include_directories(rtgi_gl_api PUBLIC
  ${PROJECT_SOURCE_DIR}/backends ${PROJECT_SOURCE_DIR}/engine ${RTGI_GL_GENERATED_DIR})
# GLEW for its types, macros and exported __glewXxx pointers (we fill them, glewInit
# never runs); rtgi_gl_context for IGLContext.
target_link_libraries(rtgi_gl_api PUBLIC GLEW::GLEW rtgi_gl_context rtgi_core)
rtgi_warnings(rtgi_gl_api)
