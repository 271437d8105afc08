#pragma once
// Registers the OpenGL backend as "gl" in the backend table. Its options choose the
// context provider (BackendOptions::context = "egl" | "osmesa" | "glfw"):
//
//     auto b = rtgi::render::createBackend("gl", {.context = "osmesa", .width = 256, .height = 256});
namespace rtgi::gl {
void registerGLBackend();
} // namespace rtgi::gl
