#include "OffscreenFrame.h"

#include "BuiltinBackends.h"
#include "render/CRenderContext.h"

namespace rtgi::tradeoff {

OffscreenFrame::OffscreenFrame(int w, int h, GLChecks checks) : width(w), height(h) {
    registerBuiltinBackends();
    // The default framebuffer is never drawn to; the frame target is this object's own.
    backend = render::createBackend("gl", {.width = 64, .height = 64,
                                           .debug = checks == GLChecks::On});
    renderer = std::make_unique<ao::CAORenderer>(dev(), resources);
    scene = std::make_unique<CDefaultSceneManager>(dev());
    frame = dev().createTexture({.width = std::uint32_t(w), .height = std::uint32_t(h), .format = render::Format::RGBA8,
                                 .bind = render::Bind::RenderTarget | render::Bind::ShaderResource, .label = "tradeoff.frame"});
    rtv = dev().createRenderTargetView({.texture = frame});
}

OffscreenFrame::~OffscreenFrame() {
    // The scene's meshes and the renderer's targets go before the device they live on.
    scene.reset();
    renderer.reset();
    if (rtv) dev().destroyRenderTargetView(rtv);
    if (frame) dev().destroyTexture(frame);
}

void OffscreenFrame::renderFrame(double time) {
    CViewport vp{0, 0, std::uint32_t(width), std::uint32_t(height), &camera};
    renderer->render(dev().context(), *scene, camera, vp, {frame, rtv}, time);
}

} // namespace rtgi::tradeoff
