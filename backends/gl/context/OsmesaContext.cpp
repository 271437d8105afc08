// OSMesa: Mesa renders into a CPU buffer of ours. The legacy headless path (Mesa removed
// OSMesa in 25.1); EGL surfaceless is the main one.
//
// This file includes <GL/osmesa.h>, which includes <GL/gl.h>; that and <GL/glew.h> cannot
// share a translation unit, so nothing here may include gl/GLApi.h.
#include "gl/context/Providers.h"

#include "core/Error.h"

#include <GL/osmesa.h>

#include <cstdint>
#include <vector>

namespace rtgi::gl::detail {
namespace {

class OsmesaContext final : public IGLContext {
public:
    explicit OsmesaContext(const ContextOptions& options)
        : width_(widthOr(options)), height_(heightOr(options)),
          buffer_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 4) {
        // OSMesa has no debug-context attribute; KHR_debug still works on its contexts.
        const auto versions = versionsToTry(options);
        for (const GLVersion v : versions) {
            const int attrs[] = {OSMESA_FORMAT, OSMESA_RGBA,
                                 OSMESA_DEPTH_BITS, 24,
                                 OSMESA_STENCIL_BITS, 8,
                                 OSMESA_PROFILE, v.major * 10 + v.minor >= 32 ? OSMESA_CORE_PROFILE : OSMESA_COMPAT_PROFILE,
                                 OSMESA_CONTEXT_MAJOR_VERSION, v.major,
                                 OSMESA_CONTEXT_MINOR_VERSION, v.minor,
                                 0};
            context_ = OSMesaCreateContextAttribs(attrs, nullptr);
            if (context_) break;
        }
        if (!context_)
            throw Error("osmesa", "OSMesaCreateContextAttribs failed for OpenGL core " + versionList(versions));
        makeCurrent();
    }

    ~OsmesaContext() override {
        if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
        OSMesaDestroyContext(context_);
    }

    const char* providerName() const override { return "osmesa"; }
    void makeCurrent() override {
        if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_))
            throw Error("osmesa", "OSMesaMakeCurrent failed (" + std::to_string(width_) + "x" +
                                      std::to_string(height_) + " buffer; the maximum is 16384)");
    }
    GLProc getProcAddress(const char* name) const override {
        return reinterpret_cast<GLProc>(OSMesaGetProcAddress(name));
    }
    void swapBuffers() override {}   // the default framebuffer is buffer_; nothing to present
    int width() const override { return width_; }
    int height() const override { return height_; }

private:
    int width_, height_;
    std::vector<std::uint8_t> buffer_;   // RGBA8, the default framebuffer
    OSMesaContext context_ = nullptr;
};

} // namespace

std::unique_ptr<IGLContext> createOsmesaContext(const ContextOptions& options) {
    return std::make_unique<OsmesaContext>(options);
}

} // namespace rtgi::gl::detail
