// A GLFW window: the interactive path (and, under Xvfb, a windowed path in CI).
#include "gl/context/Providers.h"

#include "core/Error.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>

namespace rtgi::gl::detail {
namespace {

// GLFW reports errors through one process-wide callback; keep the last message so the
// exception can say what GLFW said.
std::mutex glfwMutex;
int glfwUsers = 0;
thread_local std::string lastGlfwError;

void onGlfwError(int code, const char* description) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%x", static_cast<unsigned>(code));
    lastGlfwError = std::string(description ? description : "unknown error") + " (GLFW error " + hex + ")";
}

[[noreturn]] void fail(const std::string& what) { throw Error("glfw", what); }

void acquireGlfw() {
    std::lock_guard lock(glfwMutex);
    if (glfwUsers == 0) {
        glfwSetErrorCallback(onGlfwError);
        const char* display = std::getenv("DISPLAY");
        const char* wayland = std::getenv("WAYLAND_DISPLAY");
        if ((!display || !*display) && (!wayland || !*wayland))
            fail("cannot open a window: no display (DISPLAY unset); use --headless or run under xvfb-run");
        lastGlfwError.clear();
        if (!glfwInit())
            fail("cannot open a window: glfwInit failed: " + lastGlfwError +
                 (display ? std::string(" (DISPLAY=") + display + ")" : std::string()) +
                 "; use --headless or run under xvfb-run");
    }
    ++glfwUsers;
}

void releaseGlfw() {
    std::lock_guard lock(glfwMutex);
    if (--glfwUsers == 0) glfwTerminate();
}

class GlfwContext final : public IGLContext {
public:
    explicit GlfwContext(const ContextOptions& options) {
        acquireGlfw();
        const auto versions = versionsToTry(options);
        const std::string title = options.title.empty() ? "rtgi" : options.title;
        for (const GLVersion v : versions) {
            glfwDefaultWindowHints();
            glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, v.major);
            glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, v.minor);
            if (v.major * 10 + v.minor >= 32) {
                glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
                glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
            }
            glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, options.debug ? GLFW_TRUE : GLFW_FALSE);
            glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
            glfwWindowHint(GLFW_DEPTH_BITS, 24);
            glfwWindowHint(GLFW_STENCIL_BITS, 8);
            lastGlfwError.clear();
            window_ = glfwCreateWindow(widthOr(options), heightOr(options), title.c_str(), nullptr, nullptr);
            if (window_) break;
        }
        if (!window_) {
            const std::string why = lastGlfwError;
            releaseGlfw();
            fail("cannot open a window with OpenGL core " + versionList(versions) + ": " + why);
        }
        makeCurrent();
        glfwSwapInterval(options.vsync ? 1 : 0);
    }

    ~GlfwContext() override {
        if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
        glfwDestroyWindow(window_);
        releaseGlfw();
    }

    const char* providerName() const override { return "glfw"; }
    void makeCurrent() override { glfwMakeContextCurrent(window_); }
    // glfwGetProcAddress resolves for the current context; loadFunctions runs with this
    // one current.
    GLProc getProcAddress(const char* name) const override { return glfwGetProcAddress(name); }
    void swapBuffers() override { glfwSwapBuffers(window_); }
    int width() const override { int w = 0, h = 0; glfwGetFramebufferSize(window_, &w, &h); return w; }
    int height() const override { int w = 0, h = 0; glfwGetFramebufferSize(window_, &w, &h); return h; }
    GLFWwindow* window() const override { return window_; }
    bool shouldClose() const override { return glfwWindowShouldClose(window_) != 0; }

private:
    GLFWwindow* window_ = nullptr;
};

} // namespace

std::unique_ptr<IGLContext> createGlfwContext(const ContextOptions& options) {
    return std::make_unique<GlfwContext>(options);
}

} // namespace rtgi::gl::detail
