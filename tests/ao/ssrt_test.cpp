// Screen-space rays (--method ssrt) are the screen-space limit made real-time: the raw
// occlusion of successive frames, averaged, converges to computeScreenSpaceLimit's image of
// the same G-buffer at the same thickness (engine/reference/ScreenSpaceLimit.h), on the
// Cornell box and on a Sponza view. The limit here marches 1024 rays a pixel and the GPU
// averages kFrames frames of 8, so what is left between them is mostly the two sides' noise.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "ConvergenceViews.h"
#include "TestData.h"
#include "TestRenderer.h"
#include "ViewReference.h"
#include "ao/techniques/SSRTTechnique.h"
#include "model/ModelFactory.h"
#include "reference/Metrics.h"
#include "reference/ScreenSpaceLimit.h"
#include "scene/SceneFraming.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

constexpr std::uint32_t kSize = 128;
constexpr int kRays = 8;          // a pixel and frame
constexpr int kFrames = 96;       // averaged: 768 rays a pixel
constexpr int kLimitRays = 1024;
constexpr float kThicknessRadii = 0.4f;

struct Convergence {
    reference::AoMetrics vsLimit;
    reference::AoMetrics oneFrame;   // a single frame's raw occlusion against the limit
    double limitMean = 0;            // the limit's mean occlusion over the covered pixels
};

// The limit of the G-buffer `rig` drew last, and ssrt's raw occlusion averaged over kFrames
// frames of new rays (no denoise, no history, no blur: the technique alone).
Convergence converge(COffscreenRenderer& rig, float radius, float maxSteps) {
    AOSettings s{.method = AOMethod::SSRT, .samples = kRays, .radius = radius, .strength = 1.0f, .blur = false,
                 .denoise = false, .temporal = false,
                 .parameters = {{"rayThickness", kThicknessRadii}, {"maxSteps", maxSteps}}};
    rig.render(s);
    const int n = int(kSize);
    const tradeoff::EyeGeometry geo = tradeoff::gatherEyeGeometry(rig.scene(), rig.camera().viewDouble());
    const reference::ReferenceScene scene(geo.xyz, geo.indices);
    const tradeoff::GBufferReadback gbuffer = tradeoff::readGBuffer(rig.device(), rig.ao(), rig.camera(), n, n);
    const reference::GBufferSamples samples = tradeoff::gbufferSamples(gbuffer, scene);
    reference::ScreenSpaceLimitOptions lo;
    lo.radius = radius;
    lo.thicknesses = {kThicknessRadii * radius};
    lo.rays = kLimitRays;
    const reference::ScreenSpaceLimit limit =
        reference::computeScreenSpaceLimit(samples, {.scale = gbuffer.scale, .ortho = gbuffer.ortho}, lo);

    rig.ao().setSettings(s);
    const FrameAverage a = averageFrames(rig, kFrames);
    Convergence c;
    c.oneFrame = reference::compareAO(a.first, limit.finite[0], samples.covered, n, n);
    c.vsLimit = reference::compareAO(a.mean, limit.finite[0], samples.covered, n, n);
    const std::vector<float>& mean = a.mean;
    double limitMean = 0, gpuMean = 0;
    std::size_t covered = 0;
    for (std::size_t i = 0; i < mean.size(); ++i)
        if (samples.covered[i]) limitMean += limit.finite[0][i], gpuMean += mean[i], ++covered;
    c.limitMean = limitMean / double(std::max<std::size_t>(covered, 1));
    std::printf("[ info     ] mean occlusion: limit %.4f, ssrt %.4f over %zu pixels\n", c.limitMean,
                gpuMean / double(std::max<std::size_t>(covered, 1)), covered);
    std::printf("[ info     ] one frame %.2f dB linear, %d frames %.2f dB linear (bias %+.4f) against the limit\n",
                c.oneFrame.psnrLinear, kFrames, c.vsLimit.psnrLinear, c.vsLimit.bias);
    EXPECT_EQ(rig.device().validation().count(), 0u);
    return c;
}

// ssrt on `view`, at the r1 radius, marching every pixel a ray crosses; `out` stays empty
// where the scene or GL is missing (the test has skipped or failed then).
void convergeOn(const ConvergenceView& view, std::optional<Convergence>& out) {
    RTGI_REQUIRE_SCENE(path, view.scene);
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    out = converge(*made, showView(*made, path, view), 1024);
}

void expectConverged(const Convergence& c) {
    EXPECT_EQ(c.vsLimit.nanPixels, 0u);
    EXPECT_GE(c.vsLimit.psnrLinear, 35.0);
    EXPECT_LE(std::abs(c.vsLimit.bias), 0.003);
}

// The same ray origins as the reference and the limit: their offset along the normal.
TEST(SSRT, RaysLeaveFromTheReferencesOrigins) {
    EXPECT_EQ(ssrtConstants({.method = AOMethod::SSRT}, 0).originOffset, reference::kDefaultOriginOffset);
}

TEST(SSRT, ConvergesToTheScreenSpaceLimitOnTheCornellBox) {
    std::optional<Convergence> c;
    convergeOn(kCornellView, c);
    if (!c) return;
    expectConverged(*c);
    // Averaging is what gets it there: one frame of 8 rays is far noisier.
    EXPECT_LT(c->oneFrame.psnrLinear, c->vsLimit.psnrLinear - 6.0);
}

TEST(SSRT, ConvergesToTheScreenSpaceLimitOnSponza) {
    std::optional<Convergence> c;
    convergeOn(kSponzaView, c);
    if (c) expectConverged(*c);
}

// The hierarchical march (NearestSurfaceChain.h, hierarchicalDepth on) skips only samples that
// cannot hit or pass behind anything, so every ray gets the answer testing every sample gives:
// the raw occlusion of the same frames is the same pixel for pixel, on the Cornell box and on
// Sponza, at r1 and at four times it (rays crossing up to about 130 pixels, where the skips
// are long). A bound that is not the nearest surface (the shared depth chain's one point, an
// average, the pixel's depth where its tangent plane comes nearer) loses hits.
void expectSameAnswers(const ConvergenceView& view) {
    RTGI_REQUIRE_SCENE(path, view.scene);
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    const float r1 = showView(*made, path, view);
    for (float radius : {r1, 4.0f * r1}) {
        std::vector<float> answers[2];
        for (int hierarchical = 0; hierarchical < 2; ++hierarchical) {
            AOSettings s{.method = AOMethod::SSRT, .samples = kRays, .radius = radius, .strength = 1.0f, .blur = false,
                         .denoise = false, .temporal = false,
                         .parameters = {{"rayThickness", kThicknessRadii}, {"maxSteps", 1024.0f},
                                        {"hierarchicalDepth", float(hierarchical)}}};
            made->render(s);
            answers[hierarchical] = averageFrames(*made, 4).mean;
        }
        std::size_t differing = 0, occluded = 0;
        for (std::size_t i = 0; i < answers[0].size(); ++i) {
            if (std::abs(answers[0][i] - answers[1][i]) > 1e-4f) ++differing;
            if (answers[0][i] > 0.0f) ++occluded;
        }
        std::printf("[ info     ] radius %.3f: %zu of %zu pixels differ, %zu occluded\n", radius, differing,
                    answers[0].size(), occluded);
        EXPECT_GT(occluded, answers[0].size() / 10) << "a view with little occlusion shows nothing";
        // Float rounding at a cell's side may judge one sample of a ray by its neighbour's
        // bound: a pixel or two, never a pattern.
        EXPECT_LE(differing, answers[0].size() / 2000) << "radius " << radius;
    }
    EXPECT_EQ(made->device().validation().count(), 0u);
}

TEST(SSRT, HierarchicalMarchAnswersAsTestingEverySampleOnTheCornellBox) { expectSameAnswers(kCornellView); }
TEST(SSRT, HierarchicalMarchAnswersAsTestingEverySampleOnSponza) { expectSameAnswers(kSponzaView); }

} // namespace
} // namespace rtgi::test
