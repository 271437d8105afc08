#include "gl/GLBackend.h"

#include <any>

#include "core/CInputManager.h"
#include "core/Error.h"
#include "core/Log.h"
#include "gl/GLApi.h"
#include "gl/GLDebug.h"
#include "gl/GLDriver.h"
#include "gl/context/GLContextProvider.h"
#include "gl/GlfwInput.h"
#include "render/BackendRegistry.h"

namespace rtgi::gl {
namespace {

class GLSurface final : public render::IPresentationSurface {
public:
    explicit GLSurface(std::unique_ptr<IGLContext> context) : context_(std::move(context)) {}
    std::uint32_t width() const override { return std::uint32_t(context_->width()); }
    std::uint32_t height() const override { return std::uint32_t(context_->height()); }
    bool windowed() const override { return context_->window() != nullptr; }
    void pollEvents() override {
        if (context_->window()) pollWindowEvents();
    }
    bool shouldClose() const override { return context_->shouldClose(); }
    void setTitle(const std::string& title) override {
        if (context_->window()) setWindowTitle(context_->window(), title);
    }
    void attachInput(CInputManager& input) override {
        if (context_->window()) attachWindowInput(context_->window(), input);
    }
    std::string name() const override { return context_->providerName(); }
    IGLContext& context() { return *context_; }

private:
    std::unique_ptr<IGLContext> context_;
};

render::BackendInstance createGL(const render::BackendOptions& o) {
    GLOptions gl;
    if (o.specific.has_value()) {
        const auto* given = std::any_cast<GLOptions>(&o.specific);
        if (!given) throw Error("gl", std::string("backend options of another backend (") + o.specific.type().name() + ")");
        gl = *given;
    }
    ContextOptions co;
    co.provider = !gl.context.empty() ? gl.context : o.window ? "glfw" : "egl";
    co.width = int(o.width);
    co.height = int(o.height);
    co.title = o.title.empty() ? "rtgi" : o.title;
    co.visible = o.visible;
    co.vsync = o.vsync;
    co.debug = o.debug;
    auto context = createContext(co);
    loadFunctions(*context);
    if (o.debug) installDebugMessages();
    auto info = contextInfo();
    logInfo("gl: " + info.renderer + ", " + info.version + " via " + context->providerName());
    render::BackendInstance b;
    // The driver is made while the context is current and dies before it (member order).
    auto surface = std::make_unique<GLSurface>(std::move(context));
    b.device = std::make_unique<render::CRenderDevice>(
        std::make_unique<GLDriver>(GLDriverOptions{.checkErrors = o.debug, .context = &surface->context()}));
    b.surface = std::move(surface);
    return b;
}

} // namespace

void registerGLBackend() {
    render::registerBackend({"gl", "OpenGL 4.5+ core (contexts: egl, osmesa, glfw)", createGL});
}

} // namespace rtgi::gl
