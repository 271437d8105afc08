// The AO golden tolerances (GoldenTolerances.h) must reject real changes, not only pass
// renders: every AO-only golden with its occlusion scaled by 0.9 and by 1.1 fails them, and
// every frame with AO fails against the same scene's frame without AO. Works on the golden
// files alone (no GL), so it runs wherever the source tree is.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "GoldenTolerances.h"
#include "ImageCompare.h"

namespace rtgi::test {
namespace {

const char* const kScenes[] = {"cornell", "sponza"};
const char* const kMethods[] = {"ssao", "ssao-blur", "haao-near", "haao-far", "haao", "gtao", "bitmask"};

Image loadGolden(const std::string& relative) {
    Image img;
    EXPECT_TRUE(loadPng(goldenPath(relative), img)) << goldenPath(relative);
    return img;
}

// Multiplies each pixel's occlusion (255 - grey) by `factor`, rounded and clamped.
Image scaleOcclusion(const Image& ao, double factor) {
    Image out = ao;
    for (std::size_t p = 0; p < std::size_t(ao.width) * std::size_t(ao.height); ++p) {
        const double occ = 255.0 - ao.pixels[p * 4];
        const auto grey = std::uint8_t(255 - std::clamp(std::lround(occ * factor), 0L, 255L));
        for (int c = 0; c < 3; ++c) out.pixels[p * 4 + c] = grey;
    }
    return out;
}

TEST(AOGoldenSensitivity, ScaledOcclusionFailsEveryAoGolden) {
    for (const char* scene : kScenes)
        for (const char* method : kMethods) {
            const std::string name = std::string("ao/") + scene + "-" + method + "-ao.png";
            SCOPED_TRACE(name);
            const Image golden = loadGolden(name);
            ASSERT_GT(golden.width, 0);
            EXPECT_TRUE(compareOcclusion(golden, golden, golden::kAoOnly).pass) << "a golden must pass against itself";
            for (double factor : {0.9, 1.1}) {
                const CompareResult r = compareOcclusion(scaleOcclusion(golden, factor), golden, golden::kAoOnly);
                EXPECT_FALSE(r.pass) << "occlusion x" << factor << " passed: " << r.message;
                std::cout << "[sensitivity] " << name << " x" << factor << ": relative error " << r.meanDiff
                          << ", relative bias " << r.meanBias << ", PSNR " << r.psnr << " dB\n";
                // The bias says which way: weaker AO reads as negative.
                EXPECT_EQ(r.meanBias < 0, factor < 1.0) << r.message;
            }
        }
}

TEST(AOGoldenSensitivity, FrameWithAoFailsAgainstFrameWithout) {
    for (const char* scene : kScenes) {
        const Image none = loadGolden(std::string("ao/") + scene + "-none-frame.png");
        ASSERT_GT(none.width, 0);
        for (const char* method : kMethods) {
            const std::string name = std::string("ao/") + scene + "-" + method + "-frame.png";
            SCOPED_TRACE(name);
            const Image withAo = loadGolden(name);
            EXPECT_TRUE(compareImages(withAo, withAo, golden::kFrame).pass);
            const CompareResult r = compareImages(none, withAo, golden::kFrame);
            EXPECT_FALSE(r.pass) << "AO off passed as AO on: " << r.message;
            std::cout << "[sensitivity] " << name << " against AO off: mean difference " << r.meanDiff
                      << ", bias " << r.meanBias << " levels\n";
            // Far enough from the bound that the frame tolerance is not tuned to the edge.
            EXPECT_GE(std::abs(r.meanBias), 3.0 * golden::kFrame.maxMeanBias) << r.message;
        }
    }
}

} // namespace
} // namespace rtgi::test
