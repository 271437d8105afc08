#pragma once
// Scaffolding of the MD2 tests: a GL backend on EGL (the test skips without one), the
// resource manager for shaders, an AO renderer and a scene, and model paths.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Readback.h"
#include "BuiltinBackends.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "ao/CAORenderer.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "model/ModelFactory.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CBasicSceneManager.h"

namespace rtgi::test {

inline std::optional<std::filesystem::path> md2Model(const std::string& name) {
    return systemFile("/usr/share/assimp/models/MD2/" + name);
}

struct Md2Rig {
    explicit Md2Rig(std::uint32_t w = 64, std::uint32_t h = 64) : width(w), height(h) {
        registerBuiltinBackends();
        try {
            backend = render::createBackend("gl", {.width = 64, .height = 64});
        } catch (const Error& e) {
            skipReason = std::string("GL on EGL unavailable here: ") + e.what();
            return;
        }
        ok = true;
    }
    ~Md2Rig() {
        if (!ok) return;
        scene.reset();
        ao.reset();
        if (frameRtv) dev().destroyRenderTargetView(frameRtv);
        if (frame) dev().destroyTexture(frame);
    }
    Md2Rig(const Md2Rig&) = delete;
    Md2Rig& operator=(const Md2Rig&) = delete;

    render::CRenderDevice& dev() { return *backend.device; }
    render::CRenderContext& ctx() { return backend.device->context(); }

    void makeRenderer() {
        ao = std::make_unique<ao::CAORenderer>(dev(), resources);
        scene = std::make_unique<CDefaultSceneManager>(dev());
        frame = dev().createTexture({.width = width, .height = height, .format = render::Format::RGBA8,
                                     .bind = render::Bind::RenderTarget | render::Bind::ShaderResource, .label = "test.frame"});
        frameRtv = dev().createRenderTargetView({.texture = frame});
    }
    void render(const ao::AOSettings& s, double time) {
        ao->setSettings(s);
        scene->update(time);
        CViewport vp{0, 0, width, height, &camera};
        ao->render(ctx(), *scene, camera, vp, {frame, frameRtv}, time);
    }
    std::vector<float> readRGBA(render::TextureHandle t) { return readFloats(ctx(), t, render::ReadFormat::RGBA32F); }
    std::vector<float> readR(render::TextureHandle t) { return readFloats(ctx(), t, render::ReadFormat::R32F); }
    // RGBA8, rows top first (as files are).
    Image frameImage() {
        std::vector<std::byte> px;
        EXPECT_TRUE(ctx().readPixels(frame, px, render::ReadFormat::RGBA8));
        Image img(static_cast<int>(width), static_cast<int>(height));
        std::memcpy(img.pixels.data(), px.data(), img.pixels.size());
        return img;
    }

    bool ok = false;
    std::string skipReason;
    render::BackendInstance backend;
    CResourceManager resources;
    std::unique_ptr<ao::CAORenderer> ao;
    std::unique_ptr<CDefaultSceneManager> scene;
    CCamera camera;
    std::uint32_t width, height;
    render::TextureHandle frame;
    render::RenderTargetViewHandle frameRtv;
};

// The assimp test models (package assimp-testmodels); the test skips without them.
#define RTGI_REQUIRE_MD2_FILE(var, name)                                                   \
    auto var##_opt = ::rtgi::test::md2Model(name);                                         \
    if (!var##_opt) RTGI_SKIP_MISSING() << "assimp-testmodels absent: " << (name);          \
    const std::filesystem::path var = *var##_opt

#define RTGI_REQUIRE_MD2_RIG(rig) \
    if (!(rig).ok) RTGI_SKIP_MISSING() << (rig).skipReason

} // namespace rtgi::test
