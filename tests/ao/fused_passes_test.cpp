// The composite's fused steps on the GL backend, pixels read back from a real context:
//  - the fused frame (vertical blur taps, the last denoise level or the joint-bilateral
//    upsample done in the composite) against the unfused one (blur.v, denoise.2 and
//    upsample as passes of their own) and
//    the AO buffer a reader gets from each;
//  - the joint-bilateral upsample on a depth edge (a box in front of a far wall): closer to
//    the full-resolution AO than a bilinear upsample of the same half-resolution buffer.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "AOTestCases.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

constexpr std::uint32_t kSize = 128;

// A box standing on a floor before a far wall, lit by one light.
void boxBeforeWall(COffscreenRenderer& r) {
    r.add(makePlane(12, 12, 1));                                        // floor
    r.add(makePlane(12, 6, 1), {0, 3, -4}, rotationX(90.0f));           // wall, facing +z
    r.add(makeBox({1, 1, 1}), {0, 0.5f, 0});
    r.camera().setPerspective(glm::radians(60.0f), 0.1f, 50.0f);
    r.camera().lookAt({0.6f, 1.4f, 3.0f}, {0, 0.6f, 0});
    r.scene().lights().push_back({.name = "key", .position = {2, 4, 3}, .range = 20});
    r.scene().ambientStrength = 0.6f;
}

// The scene of every test here, on a GL renderer of its own.
class FusedPasses : public ::testing::Test {
protected:
    void SetUp() override {
        made_ = std::make_unique<TestRenderer>("gl", kSize, kSize);
        RTGI_REQUIRE_RENDERER(*made_);
        boxBeforeWall(**made_);
    }
    std::unique_ptr<TestRenderer> made_;
};

int largestDifference(const CImage& a, const CImage& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return worst;
}

bool sameValues(const FloatImage& a, const FloatImage& b) {
    return a.width == b.width && a.height == b.height && a.pixels == b.pixels;
}

struct Render {
    CImage frame;
    FloatImage occlusion, full;
};
Render renderWith(COffscreenRenderer& r, const AOSettings& s, bool fused) {
    r.ao().setFusedPasses(fused);
    r.render(s, 0.0, 2);
    Render out{r.frameImage(), r.occlusion(), r.readFloat(r.ao().fullResolutionOcclusion(), 1)};
    return out;
}

TEST_F(FusedPasses, TheFusedFrameMatchesTheUnfusedOneAndReadersGetTheSameAO) {
    COffscreenRenderer& r = **made_;
    const AOSettings blurred{.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .blur = true};
    const AOSettings half{.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .halfResolution = true};
    const AOSettings halfBlurred{.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .blur = true, .halfResolution = true};
    // GTAO's defaults: temporal accumulation, then the two-level denoise (the composite does
    // the second level).
    const AOSettings gtao{.method = AOMethod::GTAO, .samples = 16, .radius = 0.5f};
    for (const AOSettings& base : {blurred, half, halfBlurred, gtao})
        for (DebugView view : {DebugView::Final, DebugView::AOOnly}) {
            AOSettings s = base;
            s.view = view;
            SCOPED_TRACE(std::string(toString(s.method)) + (s.blur ? " blur " : " ") + (s.halfResolution ? "half " : "full ") +
                         (view == DebugView::Final ? "final" : "AO only"));
            const Render fused = renderWith(r, s, true);
            const std::vector<std::string> fusedPasses = r.ao().executedPasses();
            const Render unfused = renderWith(r, s, false);
            // The composite used the AO unrounded where unfused it reads an R16F buffer:
            // one 8-bit level at most.
            const int worst = largestDifference(fused.frame, unfused.frame);
            std::cout << "[fused] largest channel difference " << worst << "\n";
            EXPECT_LE(worst, 1);
            // Readers get the same buffers, value for value: the same shader code made them.
            EXPECT_TRUE(sameValues(fused.occlusion, unfused.occlusion));
            EXPECT_TRUE(sameValues(fused.full, unfused.full));
            EXPECT_EQ(fused.full.width, int(kSize));
            // One full-screen pass fewer fused.
            EXPECT_EQ(fusedPasses.size() + 1, r.ao().executedPasses().size());
            EXPECT_EQ(r.device().validation().count(), 0u);
        }
    // The AO changes the picture (so the comparison above could fail): AO off differs.
    const Render withAO = renderWith(r, blurred, true);
    const Render none = renderWith(r, {.method = AOMethod::None}, true);
    EXPECT_GT(largestDifference(withAO.frame, none.frame), 8);
}

TEST_F(FusedPasses, DebugViewsStillShowTheirBuffers) {
    COffscreenRenderer& r = **made_;
    std::vector<CImage> images;
    for (DebugView view : {DebugView::Final, DebugView::AOOnly, DebugView::Normals, DebugView::Depth, DebugView::Albedo}) {
        r.render({.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .blur = true, .view = view});
        images.push_back(r.frameImage());
    }
    // Each view is a picture of its own.
    for (std::size_t i = 0; i < images.size(); ++i)
        for (std::size_t j = i + 1; j < images.size(); ++j) EXPECT_GT(largestDifference(images[i], images[j]), 16) << i << " " << j;
    // The normals view of the floor (facing up, seen from above) is green-dominant.
    const CImage& n = images[2];
    const std::size_t px = (std::size_t(kSize - 4) * kSize + kSize / 2) * 4;   // bottom centre: the floor
    EXPECT_GT(n.pixels[px + 1], n.pixels[px + 0]);
    EXPECT_GT(n.pixels[px + 1], n.pixels[px + 2]);
}

TEST_F(FusedPasses, TheAOViewIsTheVisibilityTheAOBufferHolds) {
    // Every pixel of the AO-only view is grey at 1 - occlusion (white: unoccluded), as the
    // occlusion buffer holds it, within 8-bit rounding.
    COffscreenRenderer& r = **made_;
    r.render({.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .view = DebugView::AOOnly});
    const CImage view = r.frameImage();
    const FloatImage occlusion = r.occlusion();
    ASSERT_EQ(view.pixels.size(), occlusion.pixels.size() * 4);
    double worst = 0, darkest = 1;
    for (std::size_t i = 0; i < occlusion.pixels.size(); ++i) {
        const double visibility = 1.0 - std::clamp(double(occlusion.pixels[i]), 0.0, 1.0);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(view.pixels[i * 4 + std::size_t(c)] / 255.0 - visibility));
        darkest = std::min(darkest, visibility);
    }
    EXPECT_LT(darkest, 0.8) << "the scene must have occlusion for the view to show";
    EXPECT_LT(worst, 1.5 / 255.0) << "the AO view is not 1 - occlusion";
}

// Bilinear upsample of a half-resolution buffer at full-resolution pixel centres, clamped
// at the border (what the composite did before the joint-bilateral upsample).
float bilinearAt(const FloatImage& a, int x, int y, int width, int height) {
    const float sx = (float(x) + 0.5f) / float(width) * float(a.width) - 0.5f;
    const float sy = (float(y) + 0.5f) / float(height) * float(a.height) - 0.5f;
    const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
    const float fx = sx - float(x0), fy = sy - float(y0);
    auto at = [&](int u, int v) { return a.at(std::clamp(u, 0, a.width - 1), std::clamp(v, 0, a.height - 1)); };
    const float top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
    const float bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
    return top * (1 - fy) + bottom * fy;
}

TEST_F(FusedPasses, JointBilateralUpsampleKeepsDepthEdgesBetterThanBilinear) {
    COffscreenRenderer& r = **made_;
    // Blurred, so the sample noise (a 4x4 tile, at a different scale at half resolution)
    // does not hide what the upsample does at the edges.
    const AOSettings full{.method = AOMethod::SSAO, .samples = 32, .radius = 0.5f, .blur = true};
    AOSettings half = full;
    half.halfResolution = true;
    r.render(full, 0.0, 2);
    const FloatImage truth = r.occlusion();
    const FloatImage depth = r.depth();
    r.render(half, 0.0, 2);
    const FloatImage lowRes = r.occlusion();
    const FloatImage joint = r.readFloat(r.ao().fullResolutionOcclusion(), 1);
    ASSERT_EQ(lowRes.width, int(kSize / 2));
    ASSERT_EQ(joint.width, int(kSize));
    // Pixels on a depth edge: a 4-neighbour within 2 pixels lies 20 % nearer or farther.
    const int n = int(kSize);
    double jointEdge = 0, bilinearEdge = 0, jointAll = 0, bilinearAll = 0;
    int edges = 0, covered = 0;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const float d = depth.at(x, y);
            if (!(d > 0.0f)) continue;
            bool edge = false;
            for (int k = 1; k <= 2 && !edge; ++k)
                for (auto [dx, dy] : {std::pair{k, 0}, {-k, 0}, {0, k}, {0, -k}}) {
                    const int u = std::clamp(x + dx, 0, n - 1), v = std::clamp(y + dy, 0, n - 1);
                    if (std::abs(depth.at(u, v) - d) > 0.2f * d) edge = true;
                }
            const float t = truth.at(x, y);
            const double ej = std::abs(joint.at(x, y) - t), eb = std::abs(bilinearAt(lowRes, x, y, n, n) - t);
            jointAll += ej;
            bilinearAll += eb;
            ++covered;
            if (!edge) continue;
            jointEdge += ej;
            bilinearEdge += eb;
            ++edges;
        }
    ASSERT_GT(edges, 100) << "the view has no depth edge to test";
    jointEdge /= edges;
    bilinearEdge /= edges;
    jointAll /= covered;
    bilinearAll /= covered;
    std::cout << "[upsample] mean |AO - full-resolution AO| on " << edges << " edge pixels: joint-bilateral " << jointEdge
              << ", bilinear " << bilinearEdge << "; on all " << covered << " pixels: " << jointAll << ", " << bilinearAll << "\n";
    // The plane weight of smoothed AO never drops below one half (include/upsample.glsl
    // says why), so the edges keep part of the far side: measured 0.00722 against 0.00870
    // (0.83x). Without the plane weight, the texel placement alone gives 0.00769 (0.88x).
    EXPECT_LT(jointEdge, 0.86 * bilinearEdge);
    EXPECT_LE(jointAll, bilinearAll);
    EXPECT_EQ(r.device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
