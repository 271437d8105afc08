// Metrics against values computed by hand, and the heat map's colours.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/Error.h"
#include "reference/HeatMap.h"
#include "reference/Metrics.h"
#include "TestPaths.h"

using namespace rtgi::reference;

namespace {
// Written out again here so the test does not trust the library's own formula.
double srgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }
const std::vector<std::uint8_t> all4 = {1, 1, 1, 1};
} // namespace

TEST(ReferenceMetrics, HandComputed2x2) {
    const std::vector<float> est = {0.1f, 0.2f, 0.3f, 0.4f}, ref = {0.0f, 0.4f, 0.3f, 0.1f};
    // e = 0.1, -0.2, 0, 0.3
    const AoMetrics m = compareAO(est, ref, all4, 2, 2);
    EXPECT_EQ(m.pixels, 4u);
    EXPECT_NEAR(m.mae, 0.15, 1e-6);
    EXPECT_NEAR(m.rmse, std::sqrt(0.035), 1e-6);
    EXPECT_NEAR(m.bias, 0.05, 1e-6);
    EXPECT_NEAR(m.maxAbsError, 0.3, 1e-6);
    EXPECT_NEAR(m.psnrLinear, -10 * std::log10(0.035), 1e-4); // 14.559 dB
    double mse = 0;
    for (int i = 0; i < 4; ++i) {
        const double d = srgb(1 - double(est[std::size_t(i)])) - srgb(1 - double(ref[std::size_t(i)]));
        mse += d * d / 4;
    }
    EXPECT_NEAR(m.psnrSrgbVisibility, -10 * std::log10(mse), 1e-3);
    EXPECT_EQ(m.nanPixels, 0u);
}

TEST(ReferenceMetrics, IdenticalImages) {
    std::vector<float> a(64 * 48);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = float(0.5 + 0.5 * std::sin(0.37 * double(i)));
    const std::vector<std::uint8_t> mask(a.size(), 1);
    const AoMetrics m = compareAO(a, a, mask, 64, 48);
    EXPECT_EQ(m.mae, 0.0);
    EXPECT_TRUE(std::isinf(m.psnrLinear) && m.psnrLinear > 0);
    EXPECT_TRUE(std::isinf(m.psnrSrgbVisibility));
    EXPECT_NEAR(m.ssim, 1.0, 1e-9);
}

TEST(ReferenceMetrics, SsimOfNegationIsNegative) {
    const int w = 32, h = 32;
    std::vector<float> a(std::size_t(w * h)), neg(a.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            a[std::size_t(y * w + x)] = float(((x / 3 + y / 2) % 2) * 0.7 + 0.1 * std::cos(x * y));
            neg[std::size_t(y * w + x)] = 1.0f - a[std::size_t(y * w + x)];
        }
    const std::vector<std::uint8_t> mask(a.size(), 1);
    EXPECT_LT(maskedSsim(a, neg, mask, w, h), 0.0);
}

// Constant images have zero variance, so SSIM is the luminance term alone:
// (2ab + C1) / (a^2 + b^2 + C1).
TEST(ReferenceMetrics, SsimOfConstantImages) {
    const std::vector<float> a(9, 0.2f), b(9, 0.4f);
    const std::vector<std::uint8_t> mask(9, 1);
    EXPECT_NEAR(maskedSsim(a, b, mask, 3, 3), (2 * 0.2 * 0.4 + 1e-4) / (0.04 + 0.16 + 1e-4), 1e-6);
}

TEST(ReferenceMetrics, MaskExcludesPixels) {
    const std::vector<float> est = {0.1f, 0.2f, 123.0f, std::nanf("")}, ref = {0.0f, 0.4f, 0.3f, 0.1f};
    const std::vector<std::uint8_t> mask = {1, 1, 0, 0};
    const AoMetrics m = compareAO(est, ref, mask, 2, 2);
    EXPECT_EQ(m.pixels, 2u);
    EXPECT_NEAR(m.mae, 0.15, 1e-6);
    EXPECT_NEAR(m.bias, -0.05, 1e-6);
    EXPECT_NEAR(m.rmse, std::sqrt(0.025), 1e-6);
    EXPECT_EQ(m.nanPixels, 0u);
    // The masked-out outlier and NaN cannot reach SSIM either: same as with sane values there.
    const std::vector<float> sane = {0.1f, 0.2f, 0.3f, 0.1f};
    EXPECT_NEAR(m.ssim, maskedSsim(sane, ref, mask, 2, 2), 1e-12);
    EXPECT_THROW(compareAO(est, ref, std::vector<std::uint8_t>(4, 0), 2, 2), rtgi::Error);
    EXPECT_THROW(compareAO(est, ref, mask, 3, 2), rtgi::Error);
}

TEST(ReferenceMetrics, NanIsCounted) {
    const std::vector<float> est = {0.1f, std::nanf(""), 0.3f, 0.4f}, ref = {0.1f, 0.2f, 0.3f, 0.4f};
    EXPECT_EQ(compareAO(est, ref, all4, 2, 2).nanPixels, 1u);
}

TEST(ReferenceHeatMap, DivergingColours) {
    const std::vector<float> est = {0.5f, 0.75f, 0.25f, 0.9f}, ref = {0.5f, 0.5f, 0.5f, 0.1f};
    const std::vector<std::uint8_t> mask = {1, 1, 1, 0};
    const auto rgb = errorHeatMapRGB8(est, ref, mask, 2, 2, 0.25f);
    ASSERT_EQ(rgb.size(), 12u);
    EXPECT_EQ(std::vector<std::uint8_t>(rgb.begin(), rgb.begin() + 3), (std::vector<std::uint8_t>{255, 255, 255}));
    EXPECT_EQ(std::vector<std::uint8_t>(rgb.begin() + 3, rgb.begin() + 6), (std::vector<std::uint8_t>{255, 0, 0}));
    EXPECT_EQ(std::vector<std::uint8_t>(rgb.begin() + 6, rgb.begin() + 9), (std::vector<std::uint8_t>{0, 0, 255}));
    EXPECT_EQ(std::vector<std::uint8_t>(rgb.begin() + 9, rgb.end()), (std::vector<std::uint8_t>{0, 0, 0}));

    const auto dir = rtgi::test::testOutputRoot() / "reference";
    writeErrorHeatMap(dir / "heatmap.png", est, ref, mask, 2, 2);
    writeVisibilityImage(dir / "visibility.png", ref, mask, 2, 2);
    EXPECT_GT(std::filesystem::file_size(dir / "heatmap.png"), 0u);
    EXPECT_GT(std::filesystem::file_size(dir / "visibility.png"), 0u);
    EXPECT_THROW(writeErrorHeatMap(dir / "heatmap.unknown-extension", est, ref, mask, 2, 2), rtgi::Error);
}
