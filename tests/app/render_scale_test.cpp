// rtgi-demo's render scale as a user meets it: headless it is 1 (numbers stay comparable);
// --render-scale S renders the 3D frame smaller and upscales it to the full frame; in a
// window (under Xvfb) the scale follows --target-fps, and once settled it does not pump:
// one step at a time, at least a second apart.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "ImageCompare.h"
#include "RunProgram.h"
#include "TestData.h"

namespace rtgi::test {
namespace {

const std::string kDemo = rtgi::test::demoPath();
constexpr float kStep = 1.0f / 16.0f;   // CDynamicResolution's grid

struct ScaleLine {
    unsigned long long frame = 0;
    double seconds = 0, ms = 0;
    float scale = 0;
    bool settling = false;
};

// The --print-render-scale lines, in order.
std::vector<ScaleLine> scaleLines(const std::string& output) {
    std::vector<ScaleLine> out;
    const std::regex re(R"(frame (\d+) at ([0-9.]+) s: ([0-9.]+) ms, render scale ([0-9.]+)( \(settling\))?)");
    for (auto it = std::sregex_iterator(output.begin(), output.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back({std::stoull((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3]), std::stof((*it)[4]), (*it)[5].matched});
    return out;
}

bool haveDisplay() {
    const char* d = std::getenv("DISPLAY");
    return d && *d;
}

TEST(RenderScale, HeadlessIsFullSize) {
    auto r = runProgram(kDemo, {"--headless", "--size", "64x48", "--frames", "6", "--print-render-scale"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto lines = scaleLines(r.output);
    ASSERT_EQ(lines.size(), 5u) << r.output;   // every frame after the first has a time
    for (const ScaleLine& l : lines) {
        EXPECT_EQ(l.scale, 1.0f) << r.output;
        EXPECT_FALSE(l.settling) << r.output;
    }
}

// Half the pixels each way, upscaled: the saved frame has the full size and shows the same
// picture, softer (not the full-size frame, not a blank one).
TEST(RenderScale, AFixedScaleIsUpscaledToTheFrame) {
    const auto dir = outputDir("RenderScale");
    auto render = [&](const std::string& scale) {
        const auto out = dir / ("scale-" + scale + ".png");
        std::filesystem::remove(out);
        auto r = runProgram(kDemo, {"--headless", "--size", "256x192", "--frames", "20", "--render-scale", scale, "--print-render-scale",
                                    "--screenshot", out.string()});
        EXPECT_EQ(r.exitCode, 0) << r.output;
        for (const ScaleLine& l : scaleLines(r.output)) EXPECT_EQ(l.scale, std::stof(scale)) << r.output;
        Image image;
        EXPECT_TRUE(loadPng(out, image)) << out;
        return image;
    };
    const Image full = render("1"), half = render("0.5");
    ASSERT_EQ(half.width, 256);
    ASSERT_EQ(half.height, 192);
    const CompareResult same = compareImages(half, full, {.maxChannelDiff = 255, .maxFailingFraction = 1});
    EXPECT_GT(same.maxDiff, 8) << "the half-scale frame is the full-size one: nothing was scaled";
    EXPECT_GT(same.psnr, 20.0) << "the half-scale frame is not the same picture upscaled: " << same.message;
}

TEST(RenderScale, AWindowFollowsTheTargetFrameRateWithoutPumping) {
    if (!haveDisplay()) RTGI_SKIP_MISSING() << "no X display (run under xvfb-run: ./run.sh test does)";
    // The built-in scene at 1280x720 and the default target (30 fps), six seconds or so, the
    // user walking forward and turning for a while in the middle of it (the frame's cost moves).
    const auto script = outputDir("RenderScale") / "walk.txt";
    std::ofstream(script) << "60 key W down\n100 key W up\n100 button right down\n101 mouse 150 0\n120 mouse -150 0\n"
                             "121 button right up\n";
    auto r = runProgram(kDemo, {"--context", "glfw", "--size", "1280x720", "--frames", "200", "--print-render-scale", "--script",
                                script.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto lines = scaleLines(r.output);
    ASSERT_GT(lines.size(), 150u) << r.output;
    std::vector<ScaleLine> changes;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const ScaleLine& l = lines[i];
        EXPECT_GE(l.scale, 0.25f);
        EXPECT_LE(l.scale, 1.0f);
        EXPECT_NEAR(l.scale / kStep, std::round(l.scale / kStep), 1e-3) << "frame " << l.frame << " is off the grid";
        if (l.scale != lines[i - 1].scale && !lines[i - 1].settling) changes.push_back(l);
        if (l.scale != lines[i - 1].scale && !lines[i - 1].settling) {
            EXPECT_NEAR(std::abs(l.scale - lines[i - 1].scale), kStep, 1e-4) << "settled, frame " << l.frame << " jumped";
        }
    }
    for (std::size_t i = 1; i < changes.size(); ++i)
        EXPECT_GE(changes[i].seconds - changes[i - 1].seconds, 1.0 - 1e-3)
            << "frames " << changes[i - 1].frame << " and " << changes[i].frame << ": two changes within a second";
    // What it reached, for the log (no timing is asserted: the machine is shared).
    const ScaleLine& last = lines.back();
    double lastSecondMs = 0;
    int n = 0;
    for (const ScaleLine& l : lines)
        if (last.seconds - l.seconds < 1.0) lastSecondMs += l.ms, ++n;
    std::printf("render scale %.4f, %.1f fps over the last second\n", double(last.scale), 1000.0 * n / lastSecondMs);
}

TEST(RenderScale, AWindowGoesAsLowAsItMustAndNoLowerThanItCan) {
    if (!haveDisplay()) RTGI_SKIP_MISSING() << "no X display (run under xvfb-run: ./run.sh test does)";
    auto fast = runProgram(kDemo, {"--context", "glfw", "--size", "320x240", "--frames", "400", "--target-fps", "1000",
                                   "--no-overlay", "--print-render-scale"});
    ASSERT_EQ(fast.exitCode, 0) << fast.output;
    ASSERT_FALSE(scaleLines(fast.output).empty()) << fast.output;
    EXPECT_EQ(scaleLines(fast.output).back().scale, 0.25f) << "1000 fps asked: the scale goes to its floor";
    auto slow = runProgram(kDemo, {"--context", "glfw", "--size", "320x240", "--frames", "30", "--target-fps", "1",
                                   "--no-overlay", "--print-render-scale"});
    ASSERT_EQ(slow.exitCode, 0) << slow.output;
    for (const ScaleLine& l : scaleLines(slow.output)) EXPECT_EQ(l.scale, 1.0f) << "1 fps asked: nothing to gain below full size";
    auto fixed = runProgram(kDemo, {"--context", "glfw", "--size", "320x240", "--frames", "30", "--render-scale", "0.5",
                                    "--no-overlay", "--print-render-scale"});
    ASSERT_EQ(fixed.exitCode, 0) << fixed.output;
    for (const ScaleLine& l : scaleLines(fixed.output)) EXPECT_EQ(l.scale, 0.5f) << "--render-scale alone fixes the scale";
}

} // namespace
} // namespace rtgi::test
