// rtgi-demo as a user runs it: headless on EGL and on OSMesa against one golden image,
// the two context paths against each other, repeatability, the command line's errors,
// and (under Xvfb) a real GLFW window.
#include <gtest/gtest.h>

#include <fstream>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <utility>
#include <vector>

#include "ImageCompare.h"
#include "RunProgram.h"
#include "TestData.h"

namespace rtgi::test {
namespace {

const std::string kDemo = rtgi::test::demoPath();

// llvmpipe's rasteriser is deterministic; the margin covers EGL/OSMesa differences in
// rounding at triangle edges (seen: none, but a driver update may add some).
const Tolerance kRenderTolerance{.maxChannelDiff = 3, .maxFailingFraction = 0.002};

// `device`: where the demo renders, {"--context", "egl"} or {"--backend", "vulkan"}; `says`:
// what its statistics line must then name ("gl/egl", "vulkan/headless").
Image renderOn(const std::vector<std::string>& device, const std::string& says, const std::string& name, int frames = 30,
               const std::vector<std::string>& environment = {}) {
    const auto out = outputDir("DemoTest") / (name + ".png");
    std::filesystem::remove(out);
    std::vector<std::string> args{"--headless", "--size", "256x256", "--frames", std::to_string(frames), "--screenshot", out.string()};
    args.insert(args.begin() + 1, device.begin(), device.end());
    auto r = runProgram(kDemo, args, environment);
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(r.output.find("VUID"), std::string::npos) << "a Vulkan validation message:\n" << r.output;
    EXPECT_NE(r.output.find(", " + says + " ("), std::string::npos) << "not rendered on " << says << ":\n" << r.output;
    Image img;
    EXPECT_TRUE(loadPng(out, img)) << "no screenshot at " << out << "\n" << r.output;
    return img;
}

Image renderHeadless(const std::string& context, const std::string& name, int frames = 30) {
    return renderOn({"--context", context}, "gl/" + context, name, frames);
}

TEST(DemoTest, EglMatchesGolden) {
    Image img = renderHeadless("egl", "egl");
    auto r = compareToGolden(img, goldenPath("demo/default-scene-256.png"), outputDir("DemoTest.EglMatchesGolden"),
                             kRenderTolerance);
    EXPECT_TRUE(r.pass) << r.message;
}

TEST(DemoTest, OsmesaMatchesGolden) {
    Image img = renderHeadless("osmesa", "osmesa");
    auto r = compareToGolden(img, goldenPath("demo/default-scene-256.png"), outputDir("DemoTest.OsmesaMatchesGolden"),
                             kRenderTolerance);
    EXPECT_TRUE(r.pass) << r.message;
}

// The default scene's lights, moving object and AO on Vulkan (lavapipe here), under the
// validation layer, against GL's golden within GL's tolerance.
TEST(DemoTest, VulkanMatchesGolden) {
    Image img = renderOn({"--backend", "vulkan"}, "vulkan/headless", "vulkan", 30, {"RTGI_VULKAN_VALIDATION=1"});
    auto r = compareToGolden(img, goldenPath("demo/default-scene-256.png"), outputDir("DemoTest.VulkanMatchesGolden"),
                             kRenderTolerance);
    EXPECT_TRUE(r.pass) << r.message;
}

TEST(DemoTest, EglAndOsmesaAgree) {
    Image a = renderHeadless("egl", "agree-egl"), b = renderHeadless("osmesa", "agree-osmesa");
    auto r = compareImages(a, b, kRenderTolerance);
    EXPECT_TRUE(r.pass) << r.message;
}

TEST(DemoTest, FrameNIsTheSamePictureEveryRun) {
    Image a = renderHeadless("egl", "repeat-a", 17), b = renderHeadless("egl", "repeat-b", 17);
    auto r = compareImages(a, b, {.maxChannelDiff = 0, .maxFailingFraction = 0.0});
    EXPECT_TRUE(r.pass) << r.message;
    // ...and the scene moves: a later frame differs.
    Image c = renderHeadless("egl", "repeat-c", 60);
    EXPECT_FALSE(compareImages(a, c, {.maxChannelDiff = 8, .maxFailingFraction = 0.001}).pass)
        << "frames 17 and 60 look the same: the moving light and object did not move";
}

// A method that traces the scene builds its BVH in the background; headless, the first frame
// waits for it, so frame 1 already shows the occlusion (and is the same picture every run).
TEST(DemoTest, HeadlessSceneRaysWaitForTheirBvh) {
    const auto out = outputDir("DemoTest") / "rtao-frame1.png";
    std::filesystem::remove(out);
    auto r = runProgram(kDemo, {"--headless", "--size", "64x48", "--frames", "1", "--method", "rtao", "--samples", "4", "--view", "ao",
                                "--screenshot", out.string(), "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    Image ao;
    ASSERT_TRUE(loadPng(out, ao));
    double occlusion = 0;
    for (int y = 0; y < ao.height; ++y)
        for (int x = 0; x < ao.width; ++x) occlusion += 255.0 - double(ao.at(x, y)[0]);
    occlusion /= double(ao.width) * double(ao.height) * 255.0;
    EXPECT_GT(occlusion, 0.02) << "frame 1 of rtao shows no occlusion: it did not wait for the scene's BVH";
}

// --ao-out writes the last frame's occlusion whether or not the overlay was drawn: the same
// file both ways, no validation error, exit 0 (the overlay's font once went first, and the
// readback met its destroyed uniform buffer).
TEST(DemoTest, AoOutIsTheSameWithTheOverlay) {
    std::string bytes[2];
    for (int overlay = 0; overlay < 2; ++overlay) {
        const auto out = outputDir("DemoTest") / (overlay ? "ao-out-overlay.png" : "ao-out.png");
        std::filesystem::remove(out);
        auto r = runProgram(kDemo, {"--headless", "--size", "96x64", "--frames", "2", overlay ? "--overlay" : "--no-overlay",
                                    "--ao-out", out.string()});
        ASSERT_EQ(r.exitCode, 0) << r.output;
        EXPECT_EQ(r.output.find("validation"), std::string::npos) << r.output;
        std::ifstream in(out, std::ios::binary);
        bytes[overlay].assign(std::istreambuf_iterator<char>(in), {});
        Image ao;
        ASSERT_TRUE(loadPng(out, ao)) << out;
        EXPECT_EQ(ao.width, 96);
    }
    EXPECT_EQ(bytes[0], bytes[1]) << "the overlay changed the occlusion written";
}

TEST(DemoTest, PrintsOneLineOfStatistics) {
    auto r = runProgram(kDemo, {"--headless", "--size", "64x64", "--frames", "3"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("rtgi-demo: 3 frames 64x64, gl/egl"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("fps"), std::string::npos) << r.output;
}

TEST(DemoTest, BadCommandLineIsAUsageError) {
    for (auto args : std::vector<std::vector<std::string>>{{"--frames"}, {"--frames", "x"}, {"--size", "0x5"},
                                                            {"--context", "vulkan"}, {"--bogus"}, {"--method", "hbao"},
                                                            {"--headless", "--camera", "1,2,3"}}) {
        auto r = runProgram(kDemo, args);
        EXPECT_EQ(r.exitCode, 2) << args[0] << ": " << r.output;
        EXPECT_NE(r.output.find("usage: rtgi-demo"), std::string::npos) << r.output;
        // The message, on the first line, names the option at fault.
        const std::string& named = args[0] == "--headless" ? args[1] : args[0];
        const std::string message = r.output.substr(0, r.output.find('\n'));
        EXPECT_EQ(message.rfind("rtgi-demo: ", 0), 0u) << message;
        EXPECT_NE(message.find(named), std::string::npos) << named << ": " << message;
    }
}

TEST(DemoTest, EnumeratedValuesListWhatIsAccepted) {
    auto method = runProgram(kDemo, {"--method", "hbao"});
    EXPECT_EQ(method.exitCode, 2);
    for (const char* name : {"none", "ssao", "haao", "haao-near", "haao-far"})
        EXPECT_NE(method.output.find(name), std::string::npos) << name << " in " << method.output;
    auto context = runProgram(kDemo, {"--context", "vulkan"});
    EXPECT_NE(context.output.find("{egl,osmesa,glfw}"), std::string::npos) << context.output;
    auto view = runProgram(kDemo, {"--view", "heat"});
    EXPECT_EQ(view.exitCode, 2);
    EXPECT_NE(view.output.find("{final,ao,normals,depth,albedo,bent}"), std::string::npos) << view.output;
}

TEST(DemoTest, HelpListsEveryOption) {
    auto help = runProgram(kDemo, {"--help"});
    EXPECT_EQ(help.exitCode, 0);
    for (const char* option :
         {"--help", "--headless", "--context", "--size", "--frames", "--fixed-step", "--screenshot", "--screenshot-dir",
          "--verify-screenshot", "--script", "--overlay", "--no-overlay", "--print-camera", "--print-overlay-box",
          "--print-paths", "--wait-reference", "--backend", "--quiet", "--scene", "--data", "--camera", "--instances",
          "--animation", "--cpu-animation", "--method", "--samples", "--radius", "--falloff", "--epsilon", "--strength",
          "--blur", "--no-blur", "--denoise", "--temporal", "--neighbourhood", "--precision", "--ao-resolution", "--ao-all-light", "--view",
          "--ao-out", "--render-scale", "--target-fps", "--print-render-scale", "keys (window"})
        EXPECT_NE(help.output.find(option), std::string::npos) << option;
}

// One option style: every option --help lists is kebab-case, the technique parameters'
// too (their scene-file keys are camelCase); the old camelCase spelling is refused with a
// message naming the new one, and the new one is taken.
TEST(DemoTest, EveryOptionIsKebabCase) {
    auto help = runProgram(kDemo, {"--help"});
    ASSERT_EQ(help.exitCode, 0);
    const std::regex option("--[A-Za-z0-9][A-Za-z0-9-]*");
    const std::regex kebab("--[a-z0-9]+(-[a-z0-9]+)*");
    int seen = 0;
    for (auto it = std::sregex_iterator(help.output.begin(), help.output.end(), option); it != std::sregex_iterator(); ++it, ++seen)
        EXPECT_TRUE(std::regex_match(it->str(), kebab)) << it->str() << " in --help is not kebab-case";
    EXPECT_GT(seen, 40);
    for (const auto& [old, now] : std::vector<std::pair<std::string, std::string>>{
             {"--falloffRange", "--falloff-range"}, {"--thinOccluder", "--thin-occluder"},
             {"--radiusMultiplier", "--radius-multiplier"}, {"--coarseFactor", "--coarse-factor"},
             {"--bentNormals", "--bent-normals"}, {"--depthMip", "--depth-mip"}, {"--hybridSteps", "--hybrid-steps"}}) {
        SCOPED_TRACE(old);
        EXPECT_NE(help.output.find(now), std::string::npos);
        // A run that takes the old spelling is short: one frame of 16x16.
        auto refused = runProgram(kDemo, {old, "1", "--headless", "--size", "16x16", "--frames", "1", "--quiet"});
        EXPECT_EQ(refused.exitCode, 2) << refused.output;
        EXPECT_NE(refused.output.find(old + " is spelled " + now + " now"), std::string::npos) << refused.output;
    }
    auto taken = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "1", "--method", "gtao", "--falloff-range", "0.5",
                                    "--thin-occluder", "0.25", "--bent-normals", "on", "--quiet"});
    EXPECT_EQ(taken.exitCode, 0) << taken.output;
}

TEST(DemoTest, DenoiseAndTemporalAreOnOrOff) {
    auto r = runProgram(kDemo, {"--headless", "--size", "48x32", "--frames", "3", "--method", "ssao", "--temporal", "on",
                                "--denoise", "on"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("ao ssao 16 samples blurred denoised temporal"), std::string::npos) << r.output;
    auto off = runProgram(kDemo, {"--headless", "--size", "48x32", "--frames", "1", "--method", "ssao", "--temporal", "off"});
    ASSERT_EQ(off.exitCode, 0) << off.output;
    EXPECT_EQ(off.output.find("temporal"), std::string::npos) << off.output;
    auto bad = runProgram(kDemo, {"--temporal", "maybe"});
    EXPECT_EQ(bad.exitCode, 2) << bad.output;
    EXPECT_NE(bad.output.find("--temporal"), std::string::npos) << bad.output;
}

TEST(DemoTest, OptionsComeInAnyOrder) {
    // The same run with its options in two orders; the last of a repeated option counts.
    auto a = runProgram(kDemo, {"--headless", "--size", "64x48", "--frames", "2", "--method", "haao", "--print-camera"});
    auto b = runProgram(kDemo, {"--print-camera", "--frames", "9", "--method", "haao", "--frames", "2", "--size", "64x48",
                                "--headless"});
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    for (const auto* r : {&a, &b}) {
        EXPECT_NE(r->output.find("rtgi-demo: 2 frames 64x48"), std::string::npos) << r->output;
        EXPECT_NE(r->output.find("ao haao 16 samples"), std::string::npos) << r->output;
    }
    const auto camera = [](const std::string& out) {
        const auto at = out.find("camera eye");
        return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
    };
    EXPECT_FALSE(camera(a.output).empty()) << a.output;
    EXPECT_EQ(camera(a.output), camera(b.output));
}

TEST(DemoTest, RepeatedDataFoldersAreAllSearchedInOrder) {
    // --data repeats (every one counts), unlike the other options (the last one counts).
    auto r = runProgram(kDemo, {"--data", "/tmp/rtgi-data-a", "--headless", "--data", "/tmp/rtgi-data-b", "--frames", "1",
                                "--size", "16x16", "--print-paths", "--quiet"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const auto a = r.output.find("data /tmp/rtgi-data-a\n"), b = r.output.find("data /tmp/rtgi-data-b\n");
    ASSERT_NE(a, std::string::npos) << r.output;
    ASSERT_NE(b, std::string::npos) << r.output;
    EXPECT_LT(a, b);
}

TEST(DemoTest, UnwritableScreenshotFailsCleanly) {
    auto r = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "1", "--screenshot",
                                "/nonexistent-folder/shot.png"});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/nonexistent-folder/shot.png"), std::string::npos) << r.output;
}

TEST(DemoTest, GlfwWindowUnderXvfb) {
    const char* display = std::getenv("DISPLAY");
    if (!display || !*display) RTGI_SKIP_MISSING() << "no X display (run under xvfb-run: ./run.sh test does)";
    const auto out = outputDir("DemoTest") / "window.png";
    std::filesystem::remove(out);
    // --no-overlay: a window shows the text overlay by default; headless frames have none.
    // --render-scale 1: a window's scale follows the frame rate by default; headless it is 1.
    auto r = runProgram(kDemo, {"--context", "glfw", "--size", "256x256", "--frames", "30", "--fixed-step",
                                "0.0166666666666666667", "--no-overlay", "--render-scale", "1", "--screenshot", out.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("gl/glfw"), std::string::npos) << r.output;
    Image window;
    ASSERT_TRUE(loadPng(out, window));
    // The window draws the same frame as the headless path.
    Image headless = renderHeadless("egl", "window-reference");
    auto cmp = compareImages(window, headless, kRenderTolerance);
    EXPECT_TRUE(cmp.pass) << cmp.message;
}

TEST(DemoTest, WithoutDisplayGlfwSaysWhy) {
    auto r = runProgram(kDemo, {"--context", "glfw", "--frames", "1"}, {"DISPLAY=", "WAYLAND_DISPLAY="});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("display"), std::string::npos) << r.output;
}

} // namespace
} // namespace rtgi::test
