#pragma once
// Shared scaffolding of the AO tests: a backend (GL on EGL, or null), a scene built in
// code, a camera, a frame target, a CAORenderer, and readbacks of what it produced.
//
//     AORig rig("gl", 64, 64);                  // skips the test when EGL is unavailable
//     rig.scene->root().addChild("box").addEntity({.mesh = rig.mesh(makeBox({1, 1, 1}))});
//     rig.camera.lookAt({0, 0, 3}, {0, 0, 0});
//     rig.render({.method = AOMethod::SSAO});
//     std::vector<float> ao = rig.occlusion();  // rows top first, R32F
//
// Every error line the engine logs fails the test: the AO test binary runs under the
// logged-error check (tests/common/LoggedErrorCheck.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "Readback.h"
#include "BuiltinBackends.h"
#include "ImageCompare.h"
#include "TestData.h"
#include "ao/CAORenderer.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "core/Log.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi::test {

struct AORig {
    // Leaves `ok` false (and records why in `skipReason`) when the backend cannot be made.
    AORig(const std::string& backendName, std::uint32_t w, std::uint32_t h) {
        registerBuiltinBackends();
        try {
            backend = render::createBackend(backendName, {.width = 64, .height = 64});
        } catch (const Error& e) {
            skipReason = "backend " + backendName + " unavailable here: " + e.what();
            return;
        }
        ao = std::make_unique<ao::CAORenderer>(dev(), resources);
        scene = std::make_unique<CDefaultSceneManager>(dev());
        camera.setPerspective(glm::radians(60.0f), 0.1f, 100.0f);
        resize(w, h);
        ok = true;
    }
    ~AORig() {
        if (!ok) return;
        scene.reset();
        ao.reset();
        destroyFrame();
    }
    AORig(const AORig&) = delete;
    AORig& operator=(const AORig&) = delete;

    render::CRenderDevice& dev() { return *backend.device; }
    render::CRenderContext& ctx() { return backend.device->context(); }

    void resize(std::uint32_t w, std::uint32_t h) {
        destroyFrame();
        width = w;
        height = h;
        frame = dev().createTexture({.width = w, .height = h, .format = render::Format::RGBA8,
                                     .bind = render::Bind::RenderTarget | render::Bind::ShaderResource,
                                     .label = "test.frame"});
        frameRtv = dev().createRenderTargetView({.texture = frame});
    }

    std::shared_ptr<CMesh> mesh(const MeshData& data, const std::string& label = "mesh") {
        return CMesh::create(dev(), data, label);
    }
    // A fresh, empty scene (meshes of the old one are released).
    void resetScene() { scene = std::make_unique<CDefaultSceneManager>(dev()); }
    CSceneNode& add(const MeshData& data, const glm::vec3& translation = glm::vec3(0.0f),
                    const glm::quat& rotation = glm::quat(1, 0, 0, 0)) {
        CSceneNode& n = scene->root().addChild("n" + std::to_string(nodes++));
        n.setTranslation(translation);
        n.setRotation(rotation);
        n.addEntity({.mesh = mesh(data)});
        return n;
    }

    void render(const ao::AOSettings& s, int frames = 1) {
        ao->setSettings(s);
        scene->update(0.0);
        CViewport vp{0, 0, width, height, &camera};
        for (int i = 0; i < frames; ++i) ao->render(ctx(), *scene, camera, vp, {frame, frameRtv}, 0.0);
    }

    // R32F readback of any colour texture (first channel), rows top first.
    std::vector<float> readR(render::TextureHandle t) { return readFloats(ctx(), t, render::ReadFormat::R32F); }
    std::vector<float> readRGBA(render::TextureHandle t) { return readFloats(ctx(), t, render::ReadFormat::RGBA32F); }
    std::vector<float> occlusion() { return readR(ao->occlusionTexture()); }
    std::vector<float> depth() { return readR(ao->gbufferTextures().depth); }

    // RGBA8 readback as an Image (rows top first, as files are).
    Image readImage(render::TextureHandle t) {
        const auto* rec = dev().texture(t);
        if (!rec) return {};
        std::vector<std::byte> px;
        EXPECT_TRUE(ctx().readPixels(t, px, render::ReadFormat::RGBA8));
        Image img(int(rec->width), int(rec->height));
        std::memcpy(img.pixels.data(), px.data(), img.pixels.size());
        return img;
    }
    Image frameImage() { return readImage(frame); }
    // Visibility (1 - occlusion) as 8-bit grey, rows top first: the "AO only" picture.
    Image aoImage() {
        const auto* rec = dev().texture(ao->occlusionTexture());
        if (!rec) return {};
        const int w = int(rec->width), h = int(rec->height);
        std::vector<float> a = occlusion();
        Image img(w, h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float v = 1.0f - a[std::size_t(y) * std::size_t(w) + std::size_t(x)];
                const auto g = std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
                std::uint8_t* p = img.at(x, y);
                p[0] = p[1] = p[2] = g;
                p[3] = 255;
            }
        return img;
    }

    // World position of every G-buffer pixel with a surface (NaN where none), from the
    // linear depth the way the shaders reconstruct it; rows top first.
    std::vector<glm::vec3> worldPositions() {
        std::vector<float> d = depth();
        const glm::mat4 proj = camera.projection(float(width) / float(height));
        const glm::dmat4 inv = glm::inverse(camera.viewDouble());
        std::vector<glm::vec3> out(d.size(), glm::vec3(NAN));
        for (std::uint32_t y = 0; y < height; ++y)
            for (std::uint32_t x = 0; x < width; ++x) {
                const float z = d[std::size_t(y) * width + x];
                if (!(z > 0.0f)) continue;
                const std::uint32_t up = height - 1 - y;   // clip-space y grows upwards
                const glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                                    (float(up) + 0.5f) / float(height) * 2.0f - 1.0f);
                const glm::dvec4 v(double(ndc.x) * z / proj[0][0], double(ndc.y) * z / proj[1][1], -double(z), 1.0);
                out[std::size_t(y) * width + x] = glm::vec3(inv * v);
            }
        return out;
    }

    bool ok = false;
    std::string skipReason;
    render::BackendInstance backend;
    CResourceManager resources;
    std::unique_ptr<ao::CAORenderer> ao;
    std::unique_ptr<CDefaultSceneManager> scene;
    CCamera camera;
    std::uint32_t width = 0, height = 0;
    render::TextureHandle frame;
    render::RenderTargetViewHandle frameRtv;
    int nodes = 0;

private:
    void destroyFrame() {
        if (frameRtv) dev().destroyRenderTargetView(frameRtv);
        if (frame) dev().destroyTexture(frame);
        frameRtv = {};
        frame = {};
    }
};

#define RTGI_REQUIRE_RIG(rig)                          \
    if (!(rig).ok) RTGI_SKIP_MISSING() << (rig).skipReason

inline glm::quat rotationX(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0)); }
inline glm::quat rotationY(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)); }
inline glm::quat rotationZ(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1)); }

// One AO method variant the tests sweep (the registry's cases, techniques/TechniqueRegistry.h).
struct MethodCase {
    const char* name;
    ao::AOSettings settings;   // the method and the parameter the case fixes
    // `s` with this case's method and parameter.
    ao::AOSettings applied(ao::AOSettings s) const {
        s.method = settings.method;
        for (const auto& [key, value] : settings.parameters) s.set(key, value);
        return s;
    }
};
inline const std::vector<MethodCase>& methodCases() {
    static const std::vector<ao::TechniqueCase> cases = ao::techniqueCases();
    static const std::vector<MethodCase> out = [] {
        std::vector<MethodCase> v;
        for (const auto& c : cases) v.push_back({c.name.c_str(), c.settings});
        return v;
    }();
    return out;
}
inline MethodCase methodCase(std::string_view name) {
    for (const MethodCase& m : methodCases())
        if (m.name == name) return m;
    throw Error("test", "no technique case " + std::string(name));
}

} // namespace rtgi::test
