// Deinterleaved SSAO (engine/ao/Deinterleave.h) against ground truth on the Cornell box, the
// view and reference of cornell_psnr_test.cpp (CornellView.h): "order" reads the interleaved
// pass's texels, so its PSNR must be the interleaved pass's; "layers" reads each sample's
// depth from a grid 4 pixels coarser and may lose at most kLayersLossDb against it (it
// measured 0.10-0.21 dB less with Mesa llvmpipe). At 8, 16 and 32 samples, full and half
// resolution, unblurred (what the option changes, without the blur hiding it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "AOTestCases.h"
#include "CornellView.h"
#include "TestData.h"
#include "reference/Metrics.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

constexpr std::uint32_t kSize = 256;
constexpr double kOrderDifferenceDb = 0.01;
constexpr double kLayersLossDb = 0.3;

TEST(DeinterleavedSSAOAccuracy, KeepsThePSNROfTheInterleavedPass) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const CornellView view = setUpCornellView(rig, path, kSize);
    const float radius = view.radius;
    const tradeoff::ViewReference& v = view.reference;
    ASSERT_GT(v.stats.covered, std::size_t(kSize) * kSize / 2);

    auto psnr = [&](int samples, bool half, float deinterleave) {
        AOSettings s{.method = AOMethod::SSAO, .samples = samples, .radius = radius, .halfResolution = half};
        s.set("deinterleave", deinterleave);
        rig.render(s);
        const std::vector<float> ao = tradeoff::readOcclusion(rig.device(), rig.ao(), int(kSize), int(kSize));
        const reference::AoMetrics m = reference::compareAO(ao, v.result.ao, v.samples.covered, int(kSize), int(kSize));
        EXPECT_EQ(m.nanPixels, 0u);
        return m.psnrLinear;
    };
    for (const bool half : {false, true})
        for (const int samples : {8, 16, 32}) {
            const double off = psnr(samples, half, 0.0f), layers = psnr(samples, half, 1.0f), order = psnr(samples, half, 2.0f);
            std::printf("[ info     ] SSAO %d %s: PSNR off %.2f, layers %.2f (%+.2f), order %.2f dB\n", samples,
                        half ? "half" : "full", off, layers, layers - off, order);
            EXPECT_NEAR(order, off, kOrderDifferenceDb) << samples << (half ? " half" : " full");
            EXPECT_GE(layers, off - kLayersLossDb) << samples << (half ? " half" : " full");
        }
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
