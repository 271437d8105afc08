# Generates the GL function table from GLEW's header (run as `cmake -P`, see api.cmake).
#
#   cmake -DGLEW_HEADER=/usr/include/GL/glew.h -DOUT_HEADER=.../GLApiGenerated.h
#         -DOUT_SOURCE=.../GLApiGenerated.cpp -P gen_gl_api.cmake
#
# Why generate: Debian's glewInit resolves through GLX only (facts.md), so on EGL and
# OSMesa we fill GLEW's exported pointers (__glewXxx) ourselves from the provider's
# getProcAddress. GL 1.0/1.1 functions are not pointers in glew.h but libGL symbols that
# glvnd dispatches to its own current context -- the wrong one under OSMesa -- so the
# header redirects each of them to a pointer of ours (glClear -> rtgi_gl11_glClear).
# CMake script rather than Python: CI is a fresh Debian with only packages.txt.
cmake_minimum_required(VERSION 3.20)
foreach(v GLEW_HEADER OUT_HEADER OUT_SOURCE)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "gen_gl_api.cmake: -D${v}=... is required")
  endif()
endforeach()

# file(STRINGS) escapes the ';' that end the declarations, so each line is one element.
file(STRINGS "${GLEW_HEADER}" lines REGEX
  "^(GLAPI .* GLAPIENTRY gl[A-Za-z0-9_]+ \\(|#define gl[A-Za-z0-9_]+ GLEW_GET_FUN\\(__glew|GLEW_VAR_EXPORT GLboolean __GLEW_[A-Za-z0-9_]+|/\\* -+ GL_[A-Za-z0-9_]+ -+ \\*/)")

# A function is "required" when a GL 3.3 core context must have it: GL 1.0/1.1 core
# functions (listed by hand: glew.h's GL_VERSION_1_1 section mixes them with the
# fixed-function API core profiles removed), everything in the GL_VERSION_1_2..3_3
# sections except the compatibility-only names below, and the "core ARB" extensions GLEW
# files separately although GL 3.0-3.3 made them core.
set(core11
  glBindTexture glBlendFunc glClear glClearColor glClearDepth glClearStencil glColorMask
  glCopyTexImage1D glCopyTexImage2D glCopyTexSubImage1D glCopyTexSubImage2D glCullFace
  glDeleteTextures glDepthFunc glDepthMask glDepthRange glDisable glDrawArrays glDrawBuffer
  glDrawElements glEnable glFinish glFlush glFrontFace glGenTextures glGetBooleanv
  glGetDoublev glGetError glGetFloatv glGetIntegerv glGetString glGetTexImage
  glGetTexLevelParameterfv glGetTexLevelParameteriv glGetTexParameterfv glGetTexParameteriv
  glHint glIsEnabled glIsTexture glLineWidth glLogicOp glPixelStoref glPixelStorei
  glPointSize glPolygonMode glPolygonOffset glReadBuffer glReadPixels glScissor
  glStencilFunc glStencilMask glStencilOp glTexImage1D glTexImage2D glTexParameterf
  glTexParameterfv glTexParameteri glTexParameteriv glTexSubImage1D glTexSubImage2D
  glViewport)
set(coreSections
  GL_VERSION_1_2 GL_VERSION_1_3 GL_VERSION_1_4 GL_VERSION_1_5 GL_VERSION_2_0 GL_VERSION_2_1
  GL_VERSION_3_0 GL_VERSION_3_1 GL_VERSION_3_2 GL_VERSION_3_3
  GL_ARB_framebuffer_object GL_ARB_map_buffer_range GL_ARB_vertex_array_object
  GL_ARB_copy_buffer GL_ARB_uniform_buffer_object
  GL_ARB_draw_elements_base_vertex GL_ARB_provoking_vertex GL_ARB_sync GL_ARB_texture_multisample
  GL_ARB_blend_func_extended GL_ARB_sampler_objects GL_ARB_timer_query
  GL_ARB_vertex_type_2_10_10_10_rev)
set(compatOnly "^gl(ClientActiveTexture|MultiTexCoord|LoadTransposeMatrix|MultTransposeMatrix|FogCoord|SecondaryColor|WindowPos|ColorP|NormalP|TexCoordP|VertexP)")

set(section "")
set(decl11 "")
set(def11 "")
set(defptr11 "")
set(table "")
set(flags "")
set(n11 0)
set(nglew 0)
set(nreq 0)
set(nflags 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^/\\* -+ (GL_[A-Za-z0-9_]+) -+ \\*/")
    set(section "${CMAKE_MATCH_1}")
  elseif(line MATCHES "^GLAPI (.*) GLAPIENTRY (gl[A-Za-z0-9_]+) \\((.*)\\)")
    # Only GL_VERSION_1_1 has plain GLAPI functions; anything else would be a surprise.
    set(ret "${CMAKE_MATCH_1}")
    set(name "${CMAKE_MATCH_2}")
    set(args "${CMAKE_MATCH_3}")
    string(APPEND decl11 "extern ${ret} (GLAPIENTRY *rtgi_gl11_${name})(${args});\n")
    string(APPEND def11 "#define ${name} rtgi_gl11_${name}\n")
    string(APPEND defptr11 "${ret} (GLAPIENTRY *rtgi_gl11_${name})(${args}) = nullptr;\n")
    list(FIND core11 "${name}" i)
    if(i GREATER_EQUAL 0)
      set(req true)
      math(EXPR nreq "${nreq} + 1")
    else()
      set(req false)
    endif()
    string(APPEND table "    {\"${name}\", &rtgi_gl11_${name}, ${req}},\n")
    math(EXPR n11 "${n11} + 1")
  elseif(line MATCHES "^#define (gl[A-Za-z0-9_]+) GLEW_GET_FUN\\(__glew([A-Za-z0-9_]+)\\)")
    # The #define lines sit in their section; the GLEW_FUN_EXPORT pointers are all at
    # the end of glew.h. Every glXxx maps to __glewXxx.
    set(name "${CMAKE_MATCH_1}")
    set(glewName "__glew${CMAKE_MATCH_2}")
    list(FIND coreSections "${section}" i)
    if(i GREATER_EQUAL 0 AND NOT name MATCHES "${compatOnly}")
      set(req true)
      math(EXPR nreq "${nreq} + 1")
    else()
      set(req false)
    endif()
    string(APPEND table "    {\"${name}\", &${glewName}, ${req}},\n")
    math(EXPR nglew "${nglew} + 1")
  elseif(line MATCHES "^GLEW_VAR_EXPORT GLboolean __GLEW_([A-Za-z0-9_]+)")
    # GLEW_VERSION_x_y and GLEW_ARB_xxx flags, so code may keep testing them.
    string(APPEND flags "    {\"GL_${CMAKE_MATCH_1}\", &__GLEW_${CMAKE_MATCH_1}},\n")
    math(EXPR nflags "${nflags} + 1")
  endif()
endforeach()
if(n11 LESS 50 OR nglew LESS 1000 OR nreq LESS 300)
  message(FATAL_ERROR "gen_gl_api.cmake: ${GLEW_HEADER} does not look like glew.h "
    "(${n11} GL 1.1 functions, ${nglew} GLEW pointers, ${nreq} required)")
endif()

set(banner "// Generated by backends/gl/gen_gl_api.cmake from ${GLEW_HEADER}; do not edit.\n")
file(WRITE "${OUT_HEADER}.tmp"
"${banner}// Included by gl/GLApi.h after <GL/glew.h>: redirects the GL 1.0/1.1 functions
// (${n11}) to pointers that rtgi::gl::loadFunctions fills.
#pragma once
extern \"C\" {
${decl11}}
${def11}")
file(WRITE "${OUT_SOURCE}.tmp"
"${banner}#include \"gl/GLApi.h\"

extern \"C\" {
${defptr11}}

namespace rtgi::gl::detail {

// ${n11} GL 1.1 + ${nglew} GLEW functions, ${nreq} of them required by GL 3.3 core.
const FunctionSlot kFunctions[] = {
${table}};
const std::size_t kFunctionCount = sizeof(kFunctions) / sizeof(kFunctions[0]);

// ${nflags} GLEW flags (GL_VERSION_x_y, GL_<extension>).
const FlagSlot kFlags[] = {
${flags}};
const std::size_t kFlagCount = sizeof(kFlags) / sizeof(kFlags[0]);

} // namespace rtgi::gl::detail
")
# Touch the outputs only when they change, so a re-run does not rebuild everything.
file(COPY_FILE "${OUT_HEADER}.tmp" "${OUT_HEADER}" ONLY_IF_DIFFERENT)
file(COPY_FILE "${OUT_SOURCE}.tmp" "${OUT_SOURCE}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUT_HEADER}.tmp" "${OUT_SOURCE}.tmp")
