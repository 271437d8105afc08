// EGL without a window: Mesa's surfaceless platform, else the EGL device platform (what an
// NVIDIA machine without a display offers). No surface either: the context is made current
// with EGL_NO_SURFACE (EGL_KHR_surfaceless_context) and the backend draws into FBOs.
//
// RTGI_EGL_PLATFORM=surfaceless or =device forces one platform (to test the other path).
#include "gl/context/Providers.h"

#include "core/Error.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string>

namespace rtgi::gl::detail {
namespace {

[[noreturn]] void fail(const std::string& what) { throw Error("egl", what); }

std::string eglErrorName(EGLint e) {
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: break;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "EGL error 0x%x", static_cast<unsigned>(e));
    return buf;
}

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = list; (p = std::strstr(p, name)); p += n)
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

// eglTerminate ends a display for every context on it; EGL hands out one EGLDisplay per
// platform and device, so two of our contexts share it. Count our users and terminate
// with the last.
std::mutex displayMutex;
std::map<EGLDisplay, int> displayUsers;

void retainDisplay(EGLDisplay d) {
    std::lock_guard lock(displayMutex);
    ++displayUsers[d];
}
void releaseDisplay(EGLDisplay d) {
    std::lock_guard lock(displayMutex);
    if (--displayUsers[d] == 0) {
        displayUsers.erase(d);
        eglTerminate(d);
    }
}

class EglContext final : public IGLContext {
public:
    explicit EglContext(const ContextOptions& options)
        : width_(widthOr(options)), height_(heightOr(options)) {
        const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
        if (!client) fail("no EGL client extensions (libEGL too old, EGL 1.5 / EGL_EXT_client_extensions needed)");
        auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
        if (!getPlatformDisplay || !hasExtension(client, "EGL_EXT_platform_base"))
            fail("EGL_EXT_platform_base is not supported");

        const char* force = std::getenv("RTGI_EGL_PLATFORM");
        const std::string only = force ? force : "";
        if (!only.empty() && only != "surfaceless" && only != "device")
            fail("RTGI_EGL_PLATFORM=" + only + ": expected surfaceless or device");

        std::string tried;
        if (only.empty() || only == "surfaceless") {
            if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
                tried += "surfaceless: EGL_MESA_platform_surfaceless not supported; ";
            } else {
                EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
                std::string why;
                if (tryDisplay(d, options, why)) { platform_ = "surfaceless"; return; }
                tried += "surfaceless: " + why + "; ";
            }
        }
        if (only.empty() || only == "device") {
            auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
            if (!queryDevices || !hasExtension(client, "EGL_EXT_platform_device")) {
                tried += "device: EGL_EXT_device_enumeration/EGL_EXT_platform_device not supported; ";
            } else {
                EGLDeviceEXT devices[16];
                EGLint count = 0;
                if (!queryDevices(16, devices, &count) || count == 0) tried += "device: no EGL devices; ";
                for (EGLint i = 0; i < count; ++i) {
                    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
                    std::string why;
                    if (tryDisplay(d, options, why)) { platform_ = "device " + std::to_string(i); return; }
                    tried += "device " + std::to_string(i) + ": " + why + "; ";
                }
            }
        }
        tried.resize(tried.size() - 2);
        fail("no headless OpenGL context: " + tried);
    }

    ~EglContext() override {
        if (eglGetCurrentContext() == context_)
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
        eglDestroyContext(display_, context_);
        releaseDisplay(display_);
        // eglReleaseThread would also unbind another context current on this thread.
        if (eglGetCurrentContext() == EGL_NO_CONTEXT) eglReleaseThread();
    }

    const char* providerName() const override { return "egl"; }
    void makeCurrent() override {
        // glvnd skips an eglMakeCurrent of the context it thinks is current, but another
        // Mesa front end in the process (OSMesa) may have rebound Mesa's dispatch since;
        // releasing first makes the driver bind this context again.
        if (eglGetCurrentContext() == context_)
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (!eglMakeCurrent(display_, surface_, surface_, context_))
            fail("eglMakeCurrent: " + eglErrorName(eglGetError()));
    }
    GLProc getProcAddress(const char* name) const override { return eglGetProcAddress(name); }
    void swapBuffers() override {}   // nothing to present: rendering goes to FBOs
    int width() const override { return width_; }
    int height() const override { return height_; }
    std::string description() const override { return "egl (" + platform_ + ")"; }

private:
    // Initializes d and creates a current context on it; on failure leaves nothing behind
    // and says why.
    bool tryDisplay(EGLDisplay d, const ContextOptions& options, std::string& why) {
        if (d == EGL_NO_DISPLAY) { why = "no display (" + eglErrorName(eglGetError()) + ")"; return false; }
        EGLint major = 0, minor = 0;
        if (!eglInitialize(d, &major, &minor)) { why = "eglInitialize: " + eglErrorName(eglGetError()); return false; }
        retainDisplay(d);
        if (tryContext(d, options, why)) return true;
        releaseDisplay(d);
        return false;
    }

    bool tryContext(EGLDisplay d, const ContextOptions& options, std::string& why) {
        const char* ext = eglQueryString(d, EGL_EXTENSIONS);
        if (!eglBindAPI(EGL_OPENGL_API)) { why = "eglBindAPI(EGL_OPENGL_API): " + eglErrorName(eglGetError()); return false; }
        const bool surfaceless = hasExtension(ext, "EGL_KHR_surfaceless_context");
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!hasExtension(ext, "EGL_KHR_no_config_context") || !surfaceless) {
            const EGLint attrs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                    EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
            EGLint n = 0;
            if (!eglChooseConfig(d, attrs, &config, 1, &n) || n < 1) {
                why = "no EGL config for desktop OpenGL";
                return false;
            }
        }
        const bool khrCreateContext = hasExtension(ext, "EGL_KHR_create_context");
        const auto versions = versionsToTry(options);
        std::string last;
        for (const GLVersion v : versions) {
            EGLint attrs[16];
            int i = 0;
            attrs[i++] = EGL_CONTEXT_MAJOR_VERSION; attrs[i++] = v.major;
            attrs[i++] = EGL_CONTEXT_MINOR_VERSION; attrs[i++] = v.minor;
            if (v.major * 10 + v.minor >= 32) {
                attrs[i++] = EGL_CONTEXT_OPENGL_PROFILE_MASK; attrs[i++] = EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT;
            }
            if (options.debug && khrCreateContext) {
                attrs[i++] = EGL_CONTEXT_FLAGS_KHR; attrs[i++] = EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR;
            }
            attrs[i++] = EGL_NONE;
            context_ = eglCreateContext(d, config, EGL_NO_CONTEXT, attrs);
            if (context_ != EGL_NO_CONTEXT) break;
            last = eglErrorName(eglGetError());
        }
        if (context_ == EGL_NO_CONTEXT) {
            why = "eglCreateContext (OpenGL core " + versionList(versions) + "): " + last;
            return false;
        }
        if (!surfaceless) {
            // Without EGL_KHR_surfaceless_context a context needs some surface to be current.
            const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface_ = eglCreatePbufferSurface(d, config, pb);
        }
        if (!eglMakeCurrent(d, surface_, surface_, context_)) {
            why = "eglMakeCurrent: " + eglErrorName(eglGetError());
            if (surface_ != EGL_NO_SURFACE) eglDestroySurface(d, surface_);
            eglDestroyContext(d, context_);
            context_ = EGL_NO_CONTEXT;
            surface_ = EGL_NO_SURFACE;
            return false;
        }
        display_ = d;
        return true;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    EGLSurface surface_ = EGL_NO_SURFACE;
    std::string platform_;
    int width_, height_;
};

} // namespace

std::unique_ptr<IGLContext> createEglContext(const ContextOptions& options) {
    return std::make_unique<EglContext>(options);
}

} // namespace rtgi::gl::detail
