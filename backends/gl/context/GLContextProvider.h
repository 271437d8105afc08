#pragma once
// Where an OpenGL context comes from.
//
// The GL backend never creates a context itself: a provider does, makes it current on
// the calling thread, and hands the backend its function loader. Three providers exist:
//
//   "egl"    Mesa's surfaceless EGL platform (headless; the main path in CI), or the EGL
//            device platform on NVIDIA machines without a display.
//   "osmesa" Mesa's off-screen renderer (legacy headless path; Mesa removed it in 25.1).
//   "glfw"   a real window (needs a display; under CI, Xvfb).
//
//     auto ctx = rtgi::gl::createContext({.provider = "egl", .width = 256, .height = 256});
//     rtgi::gl::loadFunctions(*ctx);    // fills the GL function table from ctx's loader
//     ... draw into framebuffer objects; ctx->swapBuffers() presents (windowed only) ...
//
// Headless providers have no default framebuffer worth drawing into: render into FBOs.
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace rtgi::gl {

using GLProc = void (*)();

struct ContextOptions {
    std::string provider = "egl";   // "egl", "osmesa" or "glfw"
    int width = 0;                  // 0 means 640 (the window size for glfw)
    int height = 0;                 // 0 means 480
    std::string title;              // window title (glfw)
    bool visible = true;            // glfw: show the window
    bool vsync = false;             // glfw: swap interval 1
    bool debug = true;              // request a debug context (KHR_debug messages)
    int majorVersion = 0;           // 0: 4.5, the minimum (GLSL 4.50 shaders)
    int minorVersion = 0;
};

class IGLContext {
public:
    virtual ~IGLContext() = default;
    virtual const char* providerName() const = 0;
    // For logs: the provider and how it got its context, e.g. "egl (surfaceless)".
    virtual std::string description() const { return providerName(); }
    virtual void makeCurrent() = 0;
    // The provider's own loader (eglGetProcAddress, OSMesaGetProcAddress,
    // glfwGetProcAddress). Returns null for an unknown name.
    virtual GLProc getProcAddress(const char* name) const = 0;
    virtual void swapBuffers() = 0;
    virtual int width() const = 0;           // drawable size in pixels
    virtual int height() const = 0;
    virtual GLFWwindow* window() const { return nullptr; }   // glfw only
    virtual bool shouldClose() const { return false; }
};

// Creates and makes current a context; throws rtgi::Error naming the provider and the
// reason (no display, no EGL device, provider not built in, GL version too old).
std::unique_ptr<IGLContext> createContext(const ContextOptions& options);

// Providers compiled into this build, in order of preference for headless use.
std::vector<std::string> availableProviders();

} // namespace rtgi::gl
