#pragma once
// Registers the OpenGL backend as "gl" in the backend table. Its own options (in
// BackendOptions::specific) choose where the GL context comes from:
//
//     auto b = rtgi::render::createBackend("gl", {.width = 256, .height = 256,
//                                                 .specific = rtgi::gl::GLOptions{.context = "osmesa"}});
#include <string>

namespace rtgi::gl {

struct GLOptions {
    // "egl" (headless), "osmesa" (headless) or "glfw" (a window); empty: glfw when
    // BackendOptions::window asks for a window, else egl.
    std::string context;
};

void registerGLBackend();

} // namespace rtgi::gl
