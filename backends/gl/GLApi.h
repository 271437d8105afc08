#pragma once
// The OpenGL API as the GL backend sees it: include this instead of <GL/glew.h>.
//
// Code calls GL by its ordinary names (glCreateShader, glClear, glDrawElementsInstanced)
// and checks extensions with GLEW's flags (GLEW_ARB_debug_output). What differs from
// plain GLEW is who fills the function pointers: not glewInit, which Debian builds for GLX
// only (facts.md: on EGL it reports an error, on OSMesa it loads nothing), but
//
//     auto ctx = rtgi::gl::createContext({.provider = "osmesa"});
//     rtgi::gl::loadFunctions(*ctx);      // once per context, with it current
//     glClearColor(0, 0, 0, 1);           // now dispatches to ctx's driver
//
// which asks the context's own loader (eglGetProcAddress, OSMesaGetProcAddress,
// glfwGetProcAddress) for every function glew.h knows.
//
// The GL 1.0/1.1 functions (glClear, glViewport, glReadPixels, glGetString, ...) are
// exported by libGL rather than loaded by GLEW, and libGL (glvnd) dispatches them to the
// context glvnd made current -- not to an OSMesa one. So this header redirects each of
// them, by macro, to a pointer that loadFunctions fills too (glClear -> rtgi_gl11_glClear;
// the list is generated from glew.h by gen_gl_api.cmake). Consequences:
//  - include this header before any other GL header. glew.h's guards keep a later
//    <GL/gl.h>, <GL/glext.h> or <GLFW/glfw3.h> from declaring GL functions again; a
//    header included BEFORE it that declared glClear would make the calls bypass us;
//  - never include <GL/osmesa.h> in the same translation unit (it includes gl.h);
//  - taking &glClear gives our pointer's value, which is what a caller wants anyway;
//  - never call glewInit, glewIsSupported or glewGetExtension: they go through GLX or
//    libGL. Test GLEW_xxx flags or rtgi::gl::hasExtension instead.
//
// The pointers are process-wide. On one provider they are the same for every context
// (the driver dispatches on the current context), but they differ between providers:
// after switching from an EGL context to an OSMesa one, call loadFunctions again.
// loadFunctions is not thread-safe; call it before other threads draw.
#ifndef GLEW_NO_GLU
#define GLEW_NO_GLU
#endif
#include <GL/glew.h>

#include "gl/GLApiGenerated.h"   // generated: the GL 1.0/1.1 redirections

#include <cstddef>
#include <string>

namespace rtgi::gl {

class IGLContext;

// Fills every GL function pointer (GL 1.0 to 4.6 and extensions) from the context's
// loader and sets GLEW's GLEW_VERSION_x_y and extension flags from the context. The
// context must be current on this thread. Returns the number of functions whose address
// the loader gave (under glvnd that is nearly all of them, whether or not the driver
// implements them: glvnd hands out dispatch stubs for any gl* name, so test extension
// flags, not pointers). Throws rtgi::Error, naming the provider, when the context is
// older than GL 4.5 (the shaders are GLSL 4.50) or a function GL 3.3 core requires is
// missing (the driver calls nothing newer).
int loadFunctions(const IGLContext& context);

// What the current context is; valid after loadFunctions.
struct ContextInfo {
    std::string version;        // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
    std::string renderer;       // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string vendor;         // GL_VENDOR
    std::string glslVersion;    // GL_SHADING_LANGUAGE_VERSION
    int major = 0;              // GL_MAJOR_VERSION
    int minor = 0;              // GL_MINOR_VERSION
    bool coreProfile = false;   // GL_CONTEXT_CORE_PROFILE_BIT in GL_CONTEXT_PROFILE_MASK
    bool debugContext = false;  // GL_CONTEXT_FLAG_DEBUG_BIT in GL_CONTEXT_FLAGS
};
ContextInfo contextInfo();

// True when the current context lists the extension (GL_EXTENSIONS via glGetStringi);
// valid after loadFunctions. The GLEW flags say the same for the names GLEW knows.
bool hasExtension(const char* name);

namespace detail {
// The generated tables (GLApiGenerated.cpp). `address` is the pointer variable to fill:
// a GLEW __glewXxx global or one of our rtgi_gl11_glXxx.
struct FunctionSlot {
    const char* name;
    void* address;
    bool required;              // core in GL 3.3
};
struct FlagSlot {
    const char* name;           // "GL_VERSION_3_3", "GL_ARB_debug_output"
    GLboolean* flag;
};
extern const FunctionSlot kFunctions[];
extern const std::size_t kFunctionCount;
extern const FlagSlot kFlags[];
extern const std::size_t kFlagCount;
} // namespace detail

} // namespace rtgi::gl
