// Scene rays (--method rtao): the reference's rays traced through the scene's BVH on the GPU.
// Averaged over frames on a still view they are the reference (computeReferenceAO with
// Embree, apps/tradeoff/ViewReference.h) on the Cornell box and on a Sponza view; the BVH
// behind them (engine/ao/CSceneRays.h) follows the scene graph in the same frame, refits MD2
// entities at the frame they draw, builds in the background, and exists only while a method
// traces the scene. The hybrid (--method hybrid) comes near the reference on the same views
// with a share of the BVH rays, and counts that share.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "ConvergenceViews.h"
#include "Md2Models.h"
#include "TestData.h"
#include "TestRenderer.h"
#include "ViewReference.h"
#include "ao/CSceneRays.h"
#include "ao/techniques/RTAOTechnique.h"
#include "model/ModelFactory.h"   // loadModel
#include "reference/Metrics.h"
#include "scene/CAnimatedMesh.h"
#include "scene/MeshData.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

AOSettings rawRTAO(int rays, float radius, AOMethod method = AOMethod::RTAO) {
    return {.method = method, .samples = rays, .radius = radius, .strength = 1.0f, .blur = false, .denoise = false,
            .temporal = false};
}

// ---- Convergence to the reference -------------------------------------------------------

constexpr std::uint32_t kSize = 128;
constexpr int kRays = 8;            // a pixel and frame
constexpr int kFrames = 32;         // averaged: 256 rays a pixel
constexpr int kReferenceRays = 1024;

struct Convergence {
    reference::AoMetrics vsReference;
    reference::AoMetrics oneFrame;   // a single frame's raw occlusion against the reference
    double traced = 1.0;             // the fraction of rays traced in the BVH (hybrid)
    std::uint64_t cast = 0;          // the last frame's rays, as the hybrid counted them
    std::size_t covered = 0;         // pixels with a surface
};

// The reference of the view `rig` draws, and rtao's raw occlusion averaged over kFrames frames
// of new rays (no denoise, no history, no blur: the technique alone).
Convergence converge(COffscreenRenderer& rig, float radius, AOMethod method = AOMethod::RTAO) {
    const AOSettings s = rawRTAO(kRays, radius, method);
    rig.render(s);
    const int n = int(kSize);
    reference::ReferenceOptions o;
    o.radius = radius;
    o.minRays = o.maxRays = kReferenceRays;
    const tradeoff::ViewReference ref =
        tradeoff::computeViewReference(rig.device(), rig.ao(), rig.scene(), rig.camera(), n, n, o);

    const FrameAverage a = averageFrames(rig, kFrames);
    Convergence c;
    c.oneFrame = reference::compareAO(a.first, ref.result.ao, ref.samples.covered, n, n);
    c.vsReference = reference::compareAO(a.mean, ref.result.ao, ref.samples.covered, n, n);
    if (const auto counts = rig.ao().rayCounts()) {
        c.traced = double(counts->traced) / double(std::max<std::uint64_t>(counts->cast, 1));
        c.cast = counts->cast;
    }
    for (std::uint8_t k : ref.samples.covered) c.covered += k != 0;
    std::printf("[ info     ] %s: one frame %.2f dB linear, %d frames (%d rays) %.2f dB linear (bias %+.4f) against the "
                "reference; %.1f %% of the rays traced in the BVH\n",
                std::string(toString(method)).c_str(), c.oneFrame.psnrLinear, kFrames, kFrames * kRays, c.vsReference.psnrLinear,
                c.vsReference.bias, 100.0 * c.traced);
    EXPECT_EQ(rig.device().validation().count(), 0u);
    return c;
}

// rtao on `view` at the r1 radius, held to the reference there; nothing where the scene or
// GL is missing (the test has skipped or failed then).
void expectTheReferenceOn(const ConvergenceView& view) {
    RTGI_REQUIRE_SCENE(path, view.scene);
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    const Convergence c = converge(*made, showView(*made, path, view));
    EXPECT_EQ(c.vsReference.nanPixels, 0u);
    EXPECT_GE(c.vsReference.psnrLinear, 35.0);
    EXPECT_LE(std::abs(c.vsReference.bias), 0.005);
    // Averaging is what gets it there: one frame of 8 rays is far noisier.
    EXPECT_LT(c.oneFrame.psnrLinear, c.vsReference.psnrLinear - 6.0);
}

// The same ray origins as the reference: their offset along the normal.
TEST(RTAO, RaysLeaveFromTheReferencesOrigins) {
    EXPECT_EQ(rtaoConstants({.method = AOMethod::RTAO}, 0).originOffset, reference::kDefaultOriginOffset);
}

TEST(RTAO, AccumulatedItIsTheReferenceOnTheCornellBox) { expectTheReferenceOn(kCornellView); }
TEST(RTAO, AccumulatedItIsTheReferenceOnSponza) { expectTheReferenceOn(kSponzaView); }

// A coarse sphere with smooth normals: its shading normals lean up to 22 degrees off its
// facets, so rays about them would enter the facets; rays about the triangles' own normals,
// as the reference casts them, do not.
TEST(RTAO, AccumulatedItIsTheReferenceOnACoarseSmoothShadedSphere) {
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    made->add(makePlane(4.0f, 4.0f, 1));
    made->add(makeSphere(0.5f, 8, 4), {0.0f, 0.5f, 0.0f});
    made->camera().setPerspective(glm::radians(45.0f), 0.1f, 20.0f);
    made->camera().lookAt({0.6f, 1.2f, 1.8f}, {0.0f, 0.4f, 0.0f});
    const Convergence c = converge(*made, 0.3f);
    EXPECT_GE(c.vsReference.psnrLinear, 35.0);
    EXPECT_LE(std::abs(c.vsReference.bias), 0.005);
}

// The hybrid on `view`: near the reference for a fraction of rtao's BVH rays.
void expectHybridOn(const ConvergenceView& view, double minPsnr, double maxTraced) {
    RTGI_REQUIRE_SCENE(path, view.scene);
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    const Convergence c = converge(*made, showView(*made, path, view), AOMethod::Hybrid);
    EXPECT_EQ(c.vsReference.nanPixels, 0u);
    EXPECT_GE(c.vsReference.psnrLinear, minPsnr);
    EXPECT_LE(c.traced, maxTraced);
    EXPECT_GT(c.traced, 0.0);
    // One frame's rays: every covered pixel's, counted once.
    EXPECT_NEAR(double(c.cast), double(c.covered * kRays), 0.01 * double(c.covered * kRays));
}

// Floors 1 dB under what the fitted defaults measure here (hybridThickness 0.05 radii: Cornell
// 47.76 dB with 60.7 % of the rays in the BVH, Sponza 37.39 dB with 68.5 %; rtao 48.77 and
// 42.58 dB with all of them), and the share of rays a few points above.
TEST(Hybrid, NearTheReferenceForAFractionOfTheRaysOnTheCornellBox) { expectHybridOn(kCornellView, 46.7, 0.65); }
TEST(Hybrid, NearTheReferenceForAFractionOfTheRaysOnSponza) { expectHybridOn(kSponzaView, 36.4, 0.73); }

// ---- The scene graph, seen the same frame ----------------------------------------------

// Mean occlusion of the 3 x 3 pixels about where world point p lands (rows bottom first).
float occlusionAt(COffscreenRenderer& rig, glm::vec3 p) {
    const int w = int(rig.width()), h = int(rig.height());
    const std::vector<float> ao = tradeoff::readOcclusion(rig.device(), rig.ao(), w, h);
    const glm::vec4 clip = rig.camera().projection(float(w) / float(h)) * glm::mat4(rig.camera().viewDouble()) * glm::vec4(p, 1.0f);
    const int x = int((clip.x / clip.w * 0.5f + 0.5f) * float(w)), y = int((clip.y / clip.w * 0.5f + 0.5f) * float(h));
    float sum = 0;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
            sum += ao[std::size_t(std::clamp(y + dy, 0, h - 1)) * std::size_t(w) + std::size_t(std::clamp(x + dx, 0, w - 1))];
    return sum / 9.0f;
}

// A wall standing on a floor, moved from x = -1 to x = 1 between two frames: the floor
// beside its new place is occluded in the very frame it moved, the floor it left is not.
TEST(RTAO, AnEntityMovedInTheSceneGraphIsTracedAtItsNewPlaceInTheSameFrame) {
    TestRenderer made("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(made);
    made->add(makePlane(6.0f, 6.0f, 1));
    CSceneNode& wall = made->add(makeBox({0.1f, 1.0f, 1.0f}), {-1.0f, 0.5f, 0.0f});
    made->camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
    made->camera().lookAt({0.0f, 5.0f, 0.5f}, {0.0f, 0.0f, 0.0f});
    // On the floor 0.08 from the wall's face that looks towards the camera.
    const glm::vec3 besideOld{-0.87f, 0.0f, 0.0f}, besideNew{0.87f, 0.0f, 0.0f};
    made->render(rawRTAO(64, 0.5f));
    const float oldBefore = occlusionAt(*made, besideOld), newBefore = occlusionAt(*made, besideNew);
    wall.setTranslation({1.0f, 0.5f, 0.0f});
    made->scene().update(0.0);
    made->renderFrame();
    const float oldAfter = occlusionAt(*made, besideOld), newAfter = occlusionAt(*made, besideNew);
    std::printf("[ info     ] beside the old place %.3f -> %.3f, beside the new place %.3f -> %.3f\n", oldBefore, oldAfter,
                newBefore, newAfter);
    EXPECT_GT(oldBefore, 0.15f);
    EXPECT_LT(newBefore, 0.02f);
    EXPECT_GT(newAfter, 0.15f);
    EXPECT_LT(oldAfter, 0.02f);
}

// An MD2 entity's tree is refit at the frame the vertex shader draws, every frame its pose
// changes, and the GPU holds what the CPU built.
TEST(RTAO, AnMd2EntityIsTracedAtTheFrameItDraws) {
    RTGI_REQUIRE_MD2_FILE(path, "sydney.md2");
    TestRenderer made("gl", 32, 32);
    RTGI_REQUIRE_RENDERER(made);
    const auto sydney = CAnimatedMesh::create(made->device(), loadModel(path), "sydney");
    CSceneNode& node = made->scene().root().addChild("sydney");
    node.setScale(glm::vec3(0.04f));
    node.addEntity({.animated = sydney, .animation = sydney->play("run")});
    const CEntity& entity = node.entities().front();
    CSceneRays rays(made->device());
    rays.waitForBuild = true;
    const std::vector<std::uint32_t>& indices = sydney->cpuIndices();
    std::size_t movedFromTheFirstPose = 0;
    std::vector<glm::vec3> first;
    for (double time : {0.05, 0.33, 0.71}) {
        made->scene().update(time);
        rays.update(made->context(), made->scene(), made->camera().viewDouble(), time);
        ASSERT_TRUE(rays.ready());
        std::vector<glm::vec3> pose;
        sydney->interpolatePositions(entity.animation.sample(time), pose);
        if (first.empty()) first = pose;
        const auto& triangles = rays.scene().triangles();
        ASSERT_EQ(triangles.size(), indices.size() / 3);
        std::size_t wrong = 0;
        for (const bvh::BvhTriangle& t : triangles) {
            const std::uint32_t* v = &indices[3 * std::size_t(t.id)];
            wrong += t.v0 != pose[v[0]] || t.v1 != pose[v[1]] || t.v2 != pose[v[2]];
            movedFromTheFirstPose += t.v0 != first[v[0]];
        }
        EXPECT_EQ(wrong, 0u) << "triangles not at the pose of time " << time;
        std::vector<std::byte> gpu;
        ASSERT_TRUE(made->context().readBuffer(rays.buffers().triangles, gpu));
        ASSERT_EQ(gpu.size(), triangles.size() * sizeof(bvh::BvhTriangle));
        EXPECT_EQ(std::memcmp(gpu.data(), triangles.data(), gpu.size()), 0) << "the GPU's triangles at time " << time;
    }
    // The frames played moved the mesh: the checks above saw the animation.
    EXPECT_GT(movedFromTheFirstPose, 100u);
    EXPECT_EQ(made->device().validation().count(), 0u);
}

// ---- Cost: only while tracing, built in the background ---------------------------------

void addBoxOnFloor(COffscreenRenderer& rig) {
    rig.add(makePlane(4.0f, 4.0f, 1));
    rig.add(makeBox({0.5f, 0.5f, 0.5f}), {0.0f, 0.25f, 0.0f});
    rig.camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
    rig.camera().lookAt({1.5f, 2.0f, 2.5f}, {0.0f, 0.0f, 0.0f});
}

TEST(RTAO, TheSceneBvhExistsOnlyWhileAMethodTracesTheScene) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    addBoxOnFloor(*made);
    made->render({.method = AOMethod::SSAO});
    EXPECT_EQ(made->ao().sceneRays(), nullptr);
    const render::ResourceStats ssao = made->device().stats();
    made->render(rawRTAO(4, 0.5f));
    const CSceneRays* rays = made->ao().sceneRays();
    ASSERT_NE(rays, nullptr);
    EXPECT_TRUE(rays->ready());
    EXPECT_EQ(rays->stats().meshes, 2u);
    EXPECT_EQ(rays->stats().instances, 2u);
    EXPECT_EQ(rays->stats().triangles, 12u + 2u);
    EXPECT_EQ(made->device().stats().buffers, ssao.buffers + 4) << "the BVH's four buffers";
    EXPECT_EQ(made->device().stats().bufferBytes, ssao.bufferBytes + rays->stats().bytes) << "exactly what the scene requires";
    made->render({.method = AOMethod::SSAO});
    EXPECT_EQ(made->ao().sceneRays(), nullptr);
    EXPECT_EQ(made->device().stats().buffers, ssao.buffers) << "the BVH's buffers are gone";
    EXPECT_EQ(made->device().stats().bufferBytes, ssao.bufferBytes);
}

// No triangles at all, and a mesh whose every triangle is degenerate: nothing is hit, nothing
// fails, and the BVH says what it holds.
TEST(RTAO, AnEmptySceneAndADegenerateMeshTraceNothing) {
    TestRenderer made("gl", 32, 32);
    RTGI_REQUIRE_RENDERER(made);
    made->camera().lookAt({0.0f, 1.0f, 3.0f}, {0.0f, 0.0f, 0.0f});
    made->render(rawRTAO(4, 0.5f));
    ASSERT_NE(made->ao().sceneRays(), nullptr);
    EXPECT_TRUE(made->ao().sceneRays()->ready());
    EXPECT_EQ(made->ao().sceneRays()->stats().instances, 0u);
    MeshData flat;
    for (int i = 0; i < 3; ++i) flat.vertices.push_back({.position = {1.0f, 1.0f, 1.0f}, .normal = {0.0f, 1.0f, 0.0f}});
    flat.indices = {0, 1, 2};
    made->add(flat);
    made->render(rawRTAO(4, 0.5f));
    const std::vector<float> ao = tradeoff::readOcclusion(made->device(), made->ao(), 32, 32);
    EXPECT_EQ(*std::max_element(ao.begin(), ao.end()), 0.0f);
    EXPECT_EQ(made->ao().sceneRays()->stats().triangles, 1u);
    EXPECT_EQ(made->device().validation().count(), 0u);
}

TEST(RTAO, TheBvhBuildsInTheBackgroundAndTheSceneIsTracedOnceItIsIn) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    addBoxOnFloor(*made);
    made->ao().waitForSceneBuild = false;
    auto maxOcclusion = [&] {
        const std::vector<float> ao = tradeoff::readOcclusion(made->device(), made->ao(), 64, 64);
        return *std::max_element(ao.begin(), ao.end());
    };
    made->render(rawRTAO(16, 0.5f));
    const CSceneRays* rays = made->ao().sceneRays();
    ASSERT_NE(rays, nullptr);
    // The first frame started the build and did not wait: nothing was traced.
    EXPECT_FALSE(rays->ready());
    EXPECT_EQ(rays->stats().building, 2u);
    EXPECT_EQ(maxOcclusion(), 0.0f);
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!rays->ready() && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        made->renderFrame();
    }
    ASSERT_TRUE(rays->ready()) << "the trees of two boxes did not build in a minute";
    EXPECT_EQ(rays->stats().building, 0u);
    EXPECT_GT(maxOcclusion(), 0.2f) << "the box's corner with the floor, traced once the trees are in";
}

} // namespace
} // namespace rtgi::test
