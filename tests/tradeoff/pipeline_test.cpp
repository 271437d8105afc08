// The G-buffer -> reference pipeline sees what the GPU rendered: on an open plane the
// reference AO is 0 and SSAO is close to it; in a box corner both call the corner occluded.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "BuiltinBackends.h"
#include "ViewReference.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "reference/Metrics.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi::tradeoff {
namespace {

struct Rig {
    render::BackendInstance backend;
    CResourceManager resources;
    std::unique_ptr<ao::CAORenderer> renderer;
    std::unique_ptr<CDefaultSceneManager> scene;
    CCamera camera;
    render::TextureHandle frame;
    render::RenderTargetViewHandle rtv;
    int w = 96, h = 96;
    bool ok = false;
    std::string why;

    Rig() {
        registerBuiltinBackends();
        try {
            backend = render::createBackend("gl", {.context = "egl", .width = 64, .height = 64, .debug = false});
        } catch (const Error& e) {
            why = e.what();
            return;
        }
        renderer = std::make_unique<ao::CAORenderer>(*backend.device, resources);
        scene = std::make_unique<CDefaultSceneManager>(*backend.device);
        frame = backend.device->createTexture({.width = std::uint32_t(w), .height = std::uint32_t(h), .format = render::Format::RGBA8,
                                               .bind = render::Bind::RenderTarget | render::Bind::ShaderResource});
        rtv = backend.device->createRenderTargetView({.texture = frame});
        camera.setPerspective(glm::radians(60.0f), 0.05f, 100.0f);
        ok = true;
    }
    ~Rig() {
        if (!ok) return;
        scene.reset();
        renderer.reset();
        backend.device->destroyRenderTargetView(rtv);
        backend.device->destroyTexture(frame);
    }
    void add(const MeshData& m, glm::vec3 t, glm::quat q = glm::quat(1, 0, 0, 0)) {
        CSceneNode& n = scene->root().addChild("n" + std::to_string(nodes++));
        n.setTranslation(t);
        n.setRotation(q);
        n.addEntity({.mesh = CMesh::create(*backend.device, m, "mesh")});
    }
    void render(const ao::AOSettings& s) {
        renderer->setSettings(s);
        scene->update(0.0);
        CViewport vp{0, 0, std::uint32_t(w), std::uint32_t(h), &camera};
        for (int i = 0; i < 2; ++i) renderer->render(backend.device->context(), *scene, camera, vp, {frame, rtv}, 0.0);
    }
    int nodes = 0;
};

reference::ReferenceOptions refOptions(float radius) {
    reference::ReferenceOptions o;
    o.radius = radius;
    o.minRays = 128;
    o.maxRays = 512;
    o.targetStdError = 0.02f;
    return o;
}

TEST(TradeoffPipeline, OpenPlaneHasNoReferenceOcclusionAndSsaoAgrees) {
    Rig rig;
    if (!rig.ok) GTEST_SKIP() << "GL unavailable: " << rig.why;
    rig.add(makePlane(40, 40, 1), {0, 0, 0});
    rig.camera.lookAt({0.5f, 3.0f, 4.0f}, {0, 0, 0});
    const float radius = 0.5f;
    rig.render({.method = ao::AOMethod::SSAO, .samples = 16, .radius = radius});
    ViewReference v = computeViewReference(*rig.backend.device, *rig.renderer, *rig.scene, rig.camera, rig.w, rig.h, refOptions(radius));
    ASSERT_GT(v.stats.covered, std::size_t(rig.w * rig.h / 2));
    EXPECT_EQ(v.stats.fallbackNormals, 0u);
    EXPECT_EQ(v.stats.depthMismatch, 0u);
    EXPECT_EQ(v.result.invalidPixels, 0u);
    // Every normal is the plane's, +y in world space, in eye space.
    const glm::vec3 up = glm::normalize(glm::vec3(rig.camera.view() * glm::vec4(0, 1, 0, 0)));
    float worstAo = 0, worstNormal = 1;
    for (std::size_t i = 0; i < v.samples.covered.size(); ++i) {
        if (!v.samples.covered[i]) continue;
        worstAo = std::max(worstAo, v.result.ao[i]);
        worstNormal = std::min(worstNormal, glm::dot(glm::normalize(v.samples.normal[i]), up));
        // The reconstructed position lies on the plane y = 0.
        const glm::vec3 world = glm::vec3(glm::inverse(rig.camera.view()) * glm::vec4(v.samples.position[i], 1.0f));
        ASSERT_NEAR(world.y, 0.0f, 1e-3f * glm::length(v.samples.position[i]));
    }
    EXPECT_EQ(worstAo, 0.0f);
    EXPECT_GT(worstNormal, 0.9999f);
    const std::vector<float> gpu = readOcclusion(*rig.backend.device, *rig.renderer, rig.w, rig.h);
    const reference::AoMetrics m = reference::compareAO(gpu, v.result.ao, v.samples.covered, rig.w, rig.h);
    EXPECT_LT(m.mae, 0.03) << "SSAO on an open plane";
    EXPECT_GT(m.psnrSrgbVisibility, 25.0);
    // Half resolution upsamples to the same size and stays close too.
    rig.render({.method = ao::AOMethod::SSAO, .samples = 16, .radius = radius, .halfResolution = true});
    const std::vector<float> half = readOcclusion(*rig.backend.device, *rig.renderer, rig.w, rig.h);
    ASSERT_EQ(half.size(), gpu.size());
    EXPECT_LT(reference::compareAO(half, v.result.ao, v.samples.covered, rig.w, rig.h).mae, 0.03);
}

TEST(TradeoffPipeline, BoxCornerIsOccludedInBothTheReferenceAndSsao) {
    Rig rig;
    if (!rig.ok) GTEST_SKIP() << "GL unavailable: " << rig.why;
    // Three faces meeting at the origin: floor y = 0, walls x = 0 and z = 0, each 2 x 2.
    rig.add(makePlane(2, 2, 1), {1, 0, 1});
    rig.add(makePlane(2, 2, 1), {0, 1, 1}, glm::angleAxis(glm::radians(-90.0f), glm::vec3(0, 0, 1)));
    rig.add(makePlane(2, 2, 1), {1, 1, 0}, glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0)));
    rig.camera.lookAt({2.6f, 2.2f, 2.6f}, {0.3f, 0.3f, 0.3f});
    const float radius = 0.5f;
    rig.render({.method = ao::AOMethod::SSAO, .samples = 32, .radius = radius, .blur = true});
    ViewReference v = computeViewReference(*rig.backend.device, *rig.renderer, *rig.scene, rig.camera, rig.w, rig.h, refOptions(radius));
    const std::vector<float> gpu = readOcclusion(*rig.backend.device, *rig.renderer, rig.w, rig.h);
    const glm::mat4 inv = glm::inverse(rig.camera.view());
    double refNear = 0, gpuNear = 0, refOpen = 0, gpuOpen = 0;
    int nNear = 0, nOpen = 0;
    for (std::size_t i = 0; i < v.samples.covered.size(); ++i) {
        if (!v.samples.covered[i]) continue;
        const glm::vec3 p = glm::vec3(inv * glm::vec4(v.samples.position[i], 1.0f));
        // Distances to the three planes: the smallest is the surface the pixel is on.
        float d[3] = {std::abs(p.x), std::abs(p.y), std::abs(p.z)};
        std::sort(d, d + 3);
        if (d[1] < 0.1f * radius && d[2] < 1.5f) {   // within a tenth of a radius of an edge
            refNear += v.result.ao[i];
            gpuNear += gpu[i];
            ++nNear;
        } else if (d[1] > 1.2f * radius && d[2] < 1.8f) {   // beyond the radius of the other faces
            refOpen += v.result.ao[i];
            gpuOpen += gpu[i];
            ++nOpen;
        }
    }
    ASSERT_GT(nNear, 20);
    ASSERT_GT(nOpen, 100);
    refNear /= nNear, gpuNear /= nNear, refOpen /= nOpen, gpuOpen /= nOpen;
    EXPECT_GT(refNear, 0.25) << "reference at the edges";
    EXPECT_LT(refOpen, 0.005) << "reference away from the edges";
    EXPECT_GT(gpuNear, gpuOpen + 0.1) << "SSAO: edges darker than open floor";
    EXPECT_LT(gpuOpen, 0.05);
}

} // namespace
} // namespace rtgi::tradeoff
