// rtgi-demo's F9 as a script presses it: the reference AO of the current view is computed
// in the background, then 7 shows the GPU AO's error heat map and 6 the reference; the
// metrics are printed; pressing F9 again cancels and the demo runs on.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "ImageCompare.h"
#include "RunProgram.h"
#include "TestData.h"

namespace rtgi::test {
namespace {

namespace fs = std::filesystem;
const std::string kDemo = rtgi::test::demoPath();

fs::path writeScript(const std::string& name, const std::string& text) {
    const fs::path p = outputDir("ReferenceKeyTest") / name;
    std::ofstream(p) << text;
    return p;
}

// A cache folder of this test's own, empty, so the reference is computed (not loaded).
std::string freshCache(const std::string& name) {
    const fs::path dir = outputDir("ReferenceKeyTest") / name;
    fs::remove_all(dir);
    return "XDG_CACHE_HOME=" + dir.string();
}

std::vector<std::string> headless(const std::string& size, int frames) {
    return {"--headless", "--size", size, "--frames", std::to_string(frames), "--fixed-step", "0.0166666666666666667"};
}

Image load(const fs::path& p, const std::string& output) {
    Image img;
    EXPECT_TRUE(loadPng(p, img)) << "no picture at " << p << "\n" << output;
    return img;
}

TEST(ReferenceKeyTest, F9ThenSevenShowsTheErrorHeatMap) {
    const fs::path dir = outputDir("ReferenceKeyTest");
    const fs::path error = dir / "error.png", reference = dir / "reference.png", final = dir / "final.png";
    for (const auto& p : {error, reference, final}) fs::remove(p);
    // Frame 0 is read back after it is drawn; --wait-reference makes frame 1 wait for the
    // result, so frame 4 shows it whatever the machine's speed.
    auto script = writeScript("f9.txt", "0 key F9 down\n1 key F9 up\n3 key 7 down\n4 key 7 up\n4 screenshot " +
                                            error.string() + "\n5 key 6 down\n6 key 6 up\n6 screenshot " +
                                            reference.string() + "\n");
    auto args = headless("96x96", 8);
    args.insert(args.end(), {"--wait-reference", "--script", script.string()});
    auto r = runProgram(kDemo, args, {freshCache("cache-f9")});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("reference AO started: 96x96"), std::string::npos) << r.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex("reference AO 96x96 radius [0-9.e+-]+: PSNR ([-0-9.]+|inf) dB "
                                                          "\\(sRGB visibility\\), MAE ([0-9.]+), bias ([-+][0-9.]+)")))
        << r.output;
    EXPECT_GT(std::stod(m[2]), 0.0) << "the GPU AO equals the reference?\n" << r.output;
    EXPECT_NE(r.output.find("view reference"), std::string::npos) << "statistics name the last view\n" << r.output;

    // The final view of the same frame, without F9.
    auto plain = runProgram(kDemo, [&] {
        auto a = headless("96x96", 5);
        a.insert(a.end(), {"--screenshot", final.string()});
        return a;
    }());
    ASSERT_EQ(plain.exitCode, 0) << plain.output;

    const Image heat = load(error, r.output), ref = load(reference, r.output), fin = load(final, plain.output);
    ASSERT_EQ(heat.width, 96);
    ASSERT_EQ(heat.height, 96);
    EXPECT_FALSE(compareImages(heat, fin, {.maxChannelDiff = 8, .maxFailingFraction = 0.01}).pass)
        << "view 7 looks like the final view";
    // Blue - white - red (and black background): green is always the smaller of red and blue.
    std::size_t offScale = 0, coloured = 0, grey = 0, lit = 0;
    const std::size_t n = std::size_t(heat.width) * std::size_t(heat.height);
    for (std::size_t i = 0; i < n; ++i) {
        const int rr = heat.pixels[4 * i], g = heat.pixels[4 * i + 1], b = heat.pixels[4 * i + 2];
        if (std::abs(g - std::min(rr, b)) > 1) ++offScale;
        if (std::abs(rr - b) > 40) ++coloured;   // clearly red or clearly blue
        const int R = ref.pixels[4 * i], G = ref.pixels[4 * i + 1], B = ref.pixels[4 * i + 2];
        if (R == G && G == B) ++grey;
        if (R > 0) ++lit;
    }
    EXPECT_LE(offScale, n / 100) << "view 7 has colours the heat map does not use";
    EXPECT_GT(coloured, 0u) << "no red or blue pixel in the error view";
    EXPECT_EQ(grey, n) << "view 6 (reference visibility) is not grey";
    EXPECT_GT(lit, n / 2) << "view 6 is mostly black";
}

TEST(ReferenceKeyTest, F9TwiceCancelsAndTheDemoRunsOn) {
    // 192x192: far more rays than two frames' time, so the second F9 finds it running.
    auto script = writeScript("cancel.txt", "0 key F9 down\n1 key F9 up\n2 key F9 down\n3 key F9 up\n5 key 7 down\n");
    auto args = headless("192x192", 12);
    args.insert(args.end(), {"--script", script.string()});
    auto r = runProgram(kDemo, args, {freshCache("cache-cancel")});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("reference AO started: 192x192"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("reference AO cancelled"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("PSNR"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("12 frames 192x192"), std::string::npos) << "all frames drawn\n" << r.output;
    // 7 without a result falls back to the renderer's view.
    EXPECT_NE(r.output.find("view final"), std::string::npos) << r.output;
}

} // namespace
} // namespace rtgi::test
