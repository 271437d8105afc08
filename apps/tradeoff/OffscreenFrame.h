#pragma once
// A GL backend on EGL (no window) with an AO renderer, a scene and a colour target of its
// own size: what rtgi-tradeoff renders its views with, and what its tests render with
// (library rtgi_tradeoff).
//
//     tradeoff::OffscreenFrame f(512, 512);       // throws rtgi::Error when EGL is absent
//     f.scene->root().addChild("m").addEntity({.mesh = CMesh::create(f.dev(), model, "m")});
//     f.camera.setPerspective(glm::radians(60.0f), 0.05f, 100.0f);
//     f.camera.lookAt(eye, target);
//     f.renderer->setSettings(settings);
//     f.renderFrame();
//     std::vector<float> ao = readOcclusion(f.dev(), *f.renderer, f.width, f.height);
#include <memory>

#include "ao/CAORenderer.h"
#include "core/CResourceManager.h"
#include "render/BackendRegistry.h"
#include "scene/CCamera.h"
#include "scene/CBasicSceneManager.h"

namespace rtgi::tradeoff {

// Off for timing (the tool); tests turn on glGetError after every call and KHR_debug.
enum class GLChecks { Off, On };

struct OffscreenFrame {
    OffscreenFrame(int width, int height, GLChecks checks = GLChecks::Off);
    ~OffscreenFrame();
    OffscreenFrame(const OffscreenFrame&) = delete;
    OffscreenFrame& operator=(const OffscreenFrame&) = delete;

    render::CRenderDevice& dev() { return *backend.device; }
    // One frame of the scene through the camera into `frame`, at scene time `time`.
    void renderFrame(double time = 0.0);

    render::BackendInstance backend;
    CResourceManager resources;
    std::unique_ptr<ao::CAORenderer> renderer;
    std::unique_ptr<CDefaultSceneManager> scene;
    CCamera camera;
    render::TextureHandle frame;
    render::RenderTargetViewHandle rtv;
    int width = 0, height = 0;
};

} // namespace rtgi::tradeoff
