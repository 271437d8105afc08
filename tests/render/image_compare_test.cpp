// The golden-image comparer itself.
#include "ImageCompare.h"
#include "TestData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace {

using rtgi::test::Image;
namespace fs = std::filesystem;

Image gradient(int w, int h) {
    Image img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
            p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
            p[2] = 100;
            p[3] = 255;
        }
    return img;
}

// Clears RTGI_UPDATE_GOLDEN for one test so an approval run does not change what the
// comparer's own tests see.
struct NoUpdate {
    NoUpdate() { unsetenv("RTGI_UPDATE_GOLDEN"); }
};

// Sets (or, with nullptr, clears) one environment variable for a scope, then restores it.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value) setenv(name, value, 1);
        else unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_) setenv(name_.c_str(), old_->c_str(), 1);
        else unsetenv(name_.c_str());
    }
    ScopedEnv(const ScopedEnv&) = delete;
    ScopedEnv& operator=(const ScopedEnv&) = delete;

private:
    std::string name_;
    std::optional<std::string> old_;
};

TEST(ImageCompare, IdenticalPasses) {
    Image a = gradient(32, 16);
    auto r = rtgi::test::compareImages(a, a);
    EXPECT_TRUE(r.pass) << r.message;
    EXPECT_EQ(r.maxDiff, 0);
    EXPECT_EQ(r.failingFraction, 0.0);
}

TEST(ImageCompare, OnePixelOffByThree) {
    Image a = gradient(10, 10), b = a;    // 100 pixels
    b.at(3, 4)[1] = static_cast<std::uint8_t>(b.at(3, 4)[1] + 3);
    auto strict = rtgi::test::compareImages(a, b, {.maxChannelDiff = 2, .maxFailingFraction = 0.001});
    EXPECT_FALSE(strict.pass) << strict.message;   // 1 % of pixels fail, 0.1 % allowed
    EXPECT_EQ(strict.maxDiff, 3);
    EXPECT_DOUBLE_EQ(strict.failingFraction, 0.01);
    auto lenient = rtgi::test::compareImages(a, b, {.maxChannelDiff = 2, .maxFailingFraction = 0.01});
    EXPECT_TRUE(lenient.pass) << lenient.message;  // exactly the fraction allowed
    auto wider = rtgi::test::compareImages(a, b, {.maxChannelDiff = 3, .maxFailingFraction = 0.0});
    EXPECT_TRUE(wider.pass) << wider.message;      // within the channel tolerance
}

TEST(ImageCompare, SizeMismatchFails) {
    auto r = rtgi::test::compareImages(gradient(8, 8), gradient(8, 9));
    EXPECT_FALSE(r.pass);
    EXPECT_NE(r.message.find("sizes differ"), std::string::npos) << r.message;
}

TEST(ImageCompare, PngRoundTrip) {
    NoUpdate guard;
    const fs::path dir = rtgi::test::outputDir("ImageCompare.PngRoundTrip");
    Image a = gradient(17, 9);                    // odd width: no row padding assumptions
    a.at(0, 0)[3] = 7;                            // alpha survives
    rtgi::test::savePng(dir / "a.png", a);
    Image b;
    ASSERT_TRUE(rtgi::test::loadPng(dir / "a.png", b));
    EXPECT_EQ(b.width, 17);
    EXPECT_EQ(b.height, 9);
    EXPECT_EQ(b.channels, 4);
    EXPECT_EQ(a.pixels, b.pixels);
    Image none;
    EXPECT_FALSE(rtgi::test::loadPng(dir / "absent.png", none));
}

TEST(ImageCompare, GoldenFailureWritesThreeFiles) {
    NoUpdate guard;
    const fs::path dir = rtgi::test::outputDir("ImageCompare.GoldenFailure");
    const fs::path golden = dir / "golden" / "ramp.png";
    const fs::path failures = dir / "failures";
    fs::remove_all(failures);
    Image expected = gradient(16, 16);
    rtgi::test::savePng(golden, expected);
    EXPECT_TRUE(rtgi::test::compareToGolden(expected, golden, failures).pass);
    EXPECT_FALSE(fs::exists(failures / "ramp-actual.png")) << "a pass writes nothing";

    Image actual = expected;
    for (int x = 0; x < 16; ++x) actual.at(x, 5)[0] = static_cast<std::uint8_t>(actual.at(x, 5)[0] ^ 0x40);
    auto r = rtgi::test::compareToGolden(actual, golden, failures);
    EXPECT_FALSE(r.pass) << r.message;
    EXPECT_EQ(r.maxDiff, 64);
    EXPECT_DOUBLE_EQ(r.failingFraction, 16.0 / 256.0);
    for (const char* suffix : {"-expected.png", "-actual.png", "-diff.png"})
        EXPECT_TRUE(fs::exists(failures / (std::string("ramp") + suffix))) << suffix;
    Image diff;
    ASSERT_TRUE(rtgi::test::loadPng(failures / "ramp-diff.png", diff));
    EXPECT_EQ(diff.at(3, 5)[0], 255);             // 64, amplified and clamped
    EXPECT_EQ(diff.at(3, 6)[0], 0);
}

TEST(ImageCompare, MissingGoldenSaysHowToCreateIt) {
    NoUpdate guard;
    const fs::path dir = rtgi::test::outputDir("ImageCompare.MissingGolden");
    fs::remove_all(dir / "golden");
    auto r = rtgi::test::compareToGolden(gradient(4, 4), dir / "golden" / "new.png", dir / "failures");
    EXPECT_FALSE(r.pass);
    EXPECT_NE(r.message.find("RTGI_UPDATE_GOLDEN=1"), std::string::npos) << r.message;
    EXPECT_TRUE(fs::exists(dir / "failures" / "new-actual.png"));
}

TEST(ImageCompare, UpdateGoldenIsRefusedUnderCi) {
    const fs::path dir = rtgi::test::outputDir("ImageCompare.UpdateGoldenUnderCi");
    const fs::path golden = dir / "golden" / "approved.png";
    fs::remove_all(dir / "golden");
    ScopedEnv ci("CI", "true");
    ScopedEnv update("RTGI_UPDATE_GOLDEN", "1");
    auto r = rtgi::test::compareToGolden(gradient(8, 8), golden, dir / "failures");
    EXPECT_FALSE(r.pass);
    EXPECT_NE(r.message.find("refused while CI is set"), std::string::npos) << r.message;
    EXPECT_FALSE(fs::exists(golden)) << "nothing is approved under CI";
    auto o = rtgi::test::compareOcclusionToGolden(gradient(8, 8), golden, dir / "failures", {});
    EXPECT_FALSE(o.pass);
    EXPECT_FALSE(fs::exists(golden));
}

TEST(ImageCompare, UpdateGoldenWritesAndPasses) {
    const fs::path dir = rtgi::test::outputDir("ImageCompare.UpdateGolden");
    const fs::path golden = dir / "golden" / "approved.png";
    fs::remove_all(dir / "golden");
    ScopedEnv notCi("CI", nullptr);
    setenv("RTGI_UPDATE_GOLDEN", "1", 1);
    Image img = gradient(8, 8);
    auto r = rtgi::test::compareToGolden(img, golden, dir / "failures");
    unsetenv("RTGI_UPDATE_GOLDEN");
    EXPECT_TRUE(r.pass);
    EXPECT_NE(r.message.find("RTGI_UPDATE_GOLDEN"), std::string::npos) << r.message;
    Image back;
    ASSERT_TRUE(rtgi::test::loadPng(golden, back));
    EXPECT_EQ(back.pixels, img.pixels);
    EXPECT_TRUE(rtgi::test::compareToGolden(img, golden, dir / "failures").pass);
}

// A change spread thinly over every pixel passes the per-pixel bound; the whole-image
// bounds catch it.
TEST(ImageCompare, WholeImageBoundsCatchAThinShift) {
    NoUpdate guard;
    Image a = gradient(32, 32), darker = a;
    for (std::size_t p = 0; p < darker.pixels.size(); ++p)
        if (p % 4 != 3) darker.pixels[p] = std::uint8_t(std::max(0, darker.pixels[p] - 2));
    EXPECT_TRUE(rtgi::test::compareImages(darker, a, {.maxChannelDiff = 2, .maxFailingFraction = 0}).pass);
    auto r = rtgi::test::compareImages(darker, a, {.maxChannelDiff = 2, .maxFailingFraction = 0, .maxMeanBias = 1.0});
    EXPECT_FALSE(r.pass) << r.message;
    EXPECT_LT(r.meanBias, -1.0);
    EXPECT_NE(r.message.find("mean bias"), std::string::npos) << r.message;
    auto psnr = rtgi::test::compareImages(darker, a, {.maxChannelDiff = 2, .maxFailingFraction = 0, .minPsnr = 50});
    EXPECT_FALSE(psnr.pass) << psnr.message;
    EXPECT_NEAR(psnr.psnr, 10 * std::log10(255.0 * 255.0 / 4.0), 0.2);   // all but the darkest pixels moved by 2
}

// Occlusion is 255 - grey, and its bounds are relative to the reference's mean occlusion.
TEST(ImageCompare, OcclusionBoundsAreRelative) {
    Image golden(16, 16), weaker(16, 16);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x) {
            const std::uint8_t g = x < 8 ? 255 : 155;       // half open, half occluded by 100
            const std::uint8_t w = x < 8 ? 255 : 165;       // the occluded half 10 % weaker
            for (int c = 0; c < 3; ++c) { golden.at(x, y)[c] = g; weaker.at(x, y)[c] = w; }
            golden.at(x, y)[3] = weaker.at(x, y)[3] = 255;
        }
    const rtgi::test::OcclusionTolerance tol{.pixels = {.maxChannelDiff = 24, .maxFailingFraction = 0.01},
                                             .maxRelativeBias = 0.05};
    auto r = rtgi::test::compareOcclusion(weaker, golden, tol);
    EXPECT_FALSE(r.pass) << r.message;
    EXPECT_NEAR(r.meanBias, -0.1, 1e-9);                    // 10 levels less of a mean 50
    EXPECT_NEAR(r.meanDiff, 0.1, 1e-9);
    EXPECT_TRUE(rtgi::test::compareOcclusion(golden, golden, tol).pass);
}

} // namespace
