// Deinterleaved SSAO (engine/ao/Deinterleave.h) against the interleaved pass it replaces,
// read back from a real GL context. "order" renders the 16 layers but reads the same depth
// texels, so its AO buffer must equal the interleaved one; "layers" reads each pixel's
// depth layer, a grid 4 pixels coarser, so it may differ per pixel but not on average. Both
// at full and half resolution, perspective and orthographic, with the per-frame noise
// offset of temporal accumulation, on sizes that are no multiple of 4, and an unoccluded
// plane stays unoccluded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "AOTestCases.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

// A floor, a wall behind it and a box and a pole on it: corners, creases, depth edges.
void cornerScene(COffscreenRenderer& rig, bool ortho) {
    rig.resetScene();
    rig.add(makePlane(40, 40, 4));
    rig.add(makePlane(40, 20, 4), {0, 10, 0}, rotationX(90.0f));
    rig.add(makeBox({1.0f, 1.0f, 1.0f}), {-0.8f, 0.5f, 0.9f}, rotationY(25.0f));
    rig.add(makeCylinder(0.15f, 2.0f, 24), {0.9f, 0.0f, 0.6f});
    if (ortho) rig.camera().setOrtho(5.0f, 0.05f, 100.0f);
    else rig.camera().setPerspective(glm::radians(60.0f), 0.05f, 100.0f);
    rig.camera().lookAt({0.6f, 2.2f, 4.0f}, {0.0f, 0.5f, 0.3f});
}

struct Difference {
    double mean = 0, max = 0;
    std::size_t pixels = 0, nonFinite = 0;
};

Difference compare(const FloatImage& a, const FloatImage& b) {
    Difference d;
    EXPECT_EQ(a.pixels.size(), b.pixels.size());
    for (std::size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i) {
        if (!std::isfinite(a.pixels[i]) || !std::isfinite(b.pixels[i])) { ++d.nonFinite; continue; }
        const double e = std::abs(double(a.pixels[i]) - double(b.pixels[i]));
        d.mean += e, d.max = std::max(d.max, e), ++d.pixels;
    }
    d.mean /= double(std::max<std::size_t>(d.pixels, 1));
    return d;
}

AOSettings ssao(const char* deinterleave, bool half, bool temporal) {
    AOSettings s{.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .temporal = temporal, .halfResolution = half};
    s.set("deinterleave", std::string_view(deinterleave) == "off" ? 0.0f : std::string_view(deinterleave) == "layers" ? 1.0f : 2.0f);
    return s;
}

struct Case {
    std::uint32_t w, h;
    bool ortho, half, temporal;
};
std::string name(const Case& c) {
    return std::to_string(c.w) + "x" + std::to_string(c.h) + (c.ortho ? " ortho" : " perspective") +
           (c.half ? " half" : " full") + (c.temporal ? " temporal" : "");
}
constexpr Case kCases[] = {{160, 160, false, false, false}, {257, 131, false, false, false}, {257, 131, false, true, false},
                           {160, 160, true, false, false},  {131, 257, true, true, false},   {160, 160, false, false, true},
                           {257, 131, false, true, true}};
constexpr int kTemporalFrames = 5;   // frames 0..4: noise offsets 0, 7, 14, 5, 12

// Tolerances. "order": the same texels, the same arithmetic, into the same R16F buffer:
// equal up to half-float rounding. "layers": a sample's depth is read up to 2 pixels from
// where it lands, which moves single pixels at depth edges; the mean must stay small.
constexpr double kOrderMaxDifference = 1e-3;
constexpr double kLayersMeanDifference = 0.02;

TEST(DeinterleavedSSAO, EqualsTheInterleavedPass) {
    for (const Case& c : kCases) {
        SCOPED_TRACE(name(c));
        TestRenderer made("gl", c.w, c.h);
        RTGI_REQUIRE_RENDERER(made);
        cornerScene(*made, c.ortho);
        const int frames = c.temporal ? kTemporalFrames : 1;
        made->render(ssao("off", c.half, c.temporal), 0.0, frames);
        const FloatImage off = made->occlusion();
        ASSERT_EQ(off.width, int(c.half ? c.w / 2 : c.w));
        double occluded = 0;
        for (float v : off.pixels) occluded += v > 0.05f ? 1.0 : 0.0;
        EXPECT_GT(occluded, 0.02 * double(off.pixels.size())) << "the scene should have occlusion to compare";
        made->render(ssao("order", c.half, c.temporal), 0.0, frames);
        const FloatImage order = made->occlusion();
        made->render(ssao("layers", c.half, c.temporal), 0.0, frames);
        const FloatImage layers = made->occlusion();
        const Difference o = compare(off, order), l = compare(off, layers);
        EXPECT_EQ(o.nonFinite + l.nonFinite, 0u);
        EXPECT_LE(o.max, kOrderMaxDifference);
        EXPECT_LE(l.mean, kLayersMeanDifference);
        EXPECT_NE(layers.pixels, off.pixels) << "layers changed nothing: the depth layers are not read";
        std::printf("[ info     ] %s: order max |diff| %.5f; layers mean |diff| %.5f, max %.3f\n", name(c).c_str(), o.max,
                    l.mean, l.max);
        EXPECT_EQ(made->device().validation().count(), 0u);
    }
}

// With SSAO's depthMip on as well: far samples read the chain, the others the layers.
TEST(DeinterleavedSSAO, CombinesWithTheDepthChain) {
    TestRenderer made("gl", 257, 131);
    RTGI_REQUIRE_RENDERER(made);
    cornerScene(*made, false);
    AOSettings s = ssao("off", false, false);
    s.samples = 32, s.radius = 1.0f;   // reaches past 16 pixels: the chain's levels are read
    s.set("depthMip", 1.0f);
    made->render(s);
    const FloatImage off = made->occlusion();
    for (const float mode : {1.0f, 2.0f}) {
        s.set("deinterleave", mode);
        made->render(s);
        const Difference d = compare(off, made->occlusion());
        EXPECT_EQ(d.nonFinite, 0u);
        EXPECT_LE(mode == 2.0f ? d.max : d.mean, mode == 2.0f ? kOrderMaxDifference : kLayersMeanDifference) << mode;
    }
    EXPECT_EQ(made->device().validation().count(), 0u);
}

// The invariant of AOInvariants.UnoccludedPlaneShowsNoOcclusion..., for both builds.
TEST(DeinterleavedSSAO, UnoccludedPlaneStaysUnoccluded) {
    TestRenderer made("gl", 131, 97);
    RTGI_REQUIRE_RENDERER(made);
    made->resetScene();
    made->add(makePlane(2e4f, 2e4f, 8));
    for (const char* mode : {"layers", "order"})
        for (const bool half : {false, true})
            for (const float height : {0.05f, 2.0f, 200.0f})
                for (const float pitch : {-5.0f, -30.0f, -60.0f, -89.0f}) {
                    made->camera().setPerspective(glm::radians(60.0f), height * 0.01f, 3e4f);
                    made->camera().setPosition({0.0f, height, 0.0f});
                    made->camera().setYawPitch(glm::radians(30.0f), glm::radians(pitch));
                    made->render(ssao(mode, half, false));
                    float worst = 0.0f;
                    for (float v : made->occlusion().pixels) {
                        ASSERT_TRUE(std::isfinite(v));
                        worst = std::max(worst, v);
                    }
                    EXPECT_LE(worst, 0.01f) << mode << (half ? " half" : " full") << ", height " << height << ", pitch "
                                            << pitch;
                }
}

} // namespace
} // namespace rtgi::test
