// rtgi-demo driven by recorded input (--script), as a user at the keyboard would drive
// it: the camera walks, a hot key changes a parameter, the overlay draws text, a frame
// saved by key equals one saved by --screenshot and the framebuffer; bad scripts and bad
// scene files fail with a clear message. Window tests need an X display (xvfb-run).
#include <gtest/gtest.h>

#include <cmath>

#include <cstdlib>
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

bool haveDisplay() {
    const char* d = std::getenv("DISPLAY");
    return d && *d;
}
#define REQUIRE_DISPLAY() \
    if (!haveDisplay()) RTGI_SKIP_MISSING() << "no X display (run under xvfb-run: ./run.sh test does)"

fs::path writeScript(const std::string& name, const std::string& text) {
    const fs::path p = outputDir("InteractiveTest") / name;
    std::ofstream(p) << text;
    return p;
}

// Headless (EGL) or a real GLFW window; a fixed step makes either reproducible, and a
// window's render scale held at 1 (by default it follows the frame rate) gives it the
// headless frame's pixels.
std::vector<std::string> base(bool window, const std::string& size = "256x192") {
    std::vector<std::string> a = {"--size", size, "--fixed-step", "0.0166666666666666667"};
    if (window) a.insert(a.end(), {"--context", "glfw", "--render-scale", "1"});
    else a.insert(a.end(), {"--headless"});
    return a;
}

float cameraYaw(const std::string& output) {
    std::smatch m;
    if (!std::regex_search(output, m, std::regex("yaw ([-0-9.]+)"))) return std::nanf("");
    return std::stof(m[1]);
}

std::vector<float> cameraEye(const std::string& output) {
    std::smatch m;
    std::regex re("camera eye ([-0-9.]+),([-0-9.]+),([-0-9.]+)");
    if (!std::regex_search(output, m, re)) return {};
    return {std::stof(m[1]), std::stof(m[2]), std::stof(m[3])};
}

void walksForward(bool window) {
    auto script = writeScript(std::string("walk-") + (window ? "window" : "headless") + ".txt",
                              "# walk forward, then look right with the right button held\n"
                              "0 key W down\n"
                              "12 key W up\n"
                              "13 button right down\n"
                              "14 mouse 100 0\n"
                              "15 button right up\n");
    auto args = base(window);
    args.insert(args.end(), {"--frames", "18", "--script", script.string(), "--print-camera"});
    auto still = base(window);
    still.insert(still.end(), {"--frames", "18", "--print-camera"});
    auto moved = runProgram(kDemo, args), start = runProgram(kDemo, still);
    ASSERT_EQ(moved.exitCode, 0) << moved.output;
    ASSERT_EQ(start.exitCode, 0) << start.output;
    auto a = cameraEye(start.output), b = cameraEye(moved.output);
    ASSERT_EQ(a.size(), 3u) << start.output;
    ASSERT_EQ(b.size(), 3u) << moved.output;
    // The built-in scene's camera looks about down -Z: W walks towards -Z; 11 moving frames of 1/60 s at 3 units/s.
    EXPECT_LT(b[2], a[2] - 0.3f) << moved.output;
    // 100 px right at 0.003 rad/px turns the camera 0.3 rad from where it started.
    EXPECT_NEAR(cameraYaw(moved.output), cameraYaw(start.output) - 0.3f, 1e-3f) << start.output << moved.output;
}

TEST(InteractiveTest, ScriptWalksTheCameraHeadless) { walksForward(false); }
TEST(InteractiveTest, ScriptWalksTheCameraInAWindow) {
    REQUIRE_DISPLAY();
    walksForward(true);
}

TEST(InteractiveTest, SamplesKeyChangesTheSetting) {
    auto script = writeScript("samples.txt", "1 key Plus down\n2 key Plus up\n3 key F4 down\n4 key F4 up\n5 key 2 down\n");
    auto args = base(haveDisplay());
    args.insert(args.end(), {"--frames", "7", "--script", script.string()});
    auto r = runProgram(kDemo, args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("ao ssao 32 samples,"), std::string::npos) << "Plus doubles 16, F4 turns blur off\n" << r.output;
    EXPECT_NE(r.output.find("view ao"), std::string::npos) << "2 shows AO only\n" << r.output;
}

TEST(InteractiveTest, OverlayDrawsTextInItsBoxOnly) {
    const bool window = haveDisplay();
    const fs::path dir = outputDir("InteractiveTest");
    auto with = base(window, "400x240"), without = base(window, "400x240");
    with.insert(with.end(), {"--frames", "4", "--overlay", "--print-overlay-box", "--screenshot", (dir / "overlay-on.png").string()});
    without.insert(without.end(), {"--frames", "4", "--no-overlay", "--screenshot", (dir / "overlay-off.png").string()});
    auto a = runProgram(kDemo, with), b = runProgram(kDemo, without);
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << b.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(a.output, m, std::regex("overlay box (\\d+) (\\d+) (\\d+) (\\d+)"))) << a.output;
    const int bx = std::stoi(m[1]), by = std::stoi(m[2]), bw = std::stoi(m[3]), bh = std::stoi(m[4]);
    Image on, off;
    ASSERT_TRUE(loadPng(dir / "overlay-on.png", on));
    ASSERT_TRUE(loadPng(dir / "overlay-off.png", off));
    ASSERT_EQ(on.width, off.width);
    ASSERT_EQ(on.height, off.height);
    std::size_t inside = 0, outside = 0;
    for (int y = 0; y < on.height; ++y)
        for (int x = 0; x < on.width; ++x) {
            bool differs = false;
            for (int c = 0; c < 3; ++c) differs |= on.at(x, y)[c] != off.at(x, y)[c];
            if (!differs) continue;
            (x >= bx && x < bx + bw && y >= by && y < by + bh ? inside : outside)++;
        }
    EXPECT_GT(inside, std::size_t(bw) * std::size_t(std::min(bh, on.height)) / 4) << "the panel and its text change the box";
    EXPECT_EQ(outside, 0u) << "pixels outside the overlay box changed";
    // Text, not only a panel: within the box there are bright (glyph) pixels over a dark panel.
    std::size_t bright = 0;
    for (int y = by; y < std::min(by + bh, on.height); ++y)
        for (int x = bx; x < std::min(bx + bw, on.width); ++x) bright += on.at(x, y)[0] > 230 && on.at(x, y)[1] > 230;
    EXPECT_GT(bright, 200u);
    // Headless, the overlay is off unless asked for (so the golden image stays valid).
    if (!window) {
        auto q = runProgram(kDemo, {"--headless", "--size", "64x64", "--frames", "1", "--print-overlay-box"});
        EXPECT_NE(q.output.find("overlay box none"), std::string::npos) << q.output;
    }
}

void keyShotMatches(bool window) {
    const fs::path dir = outputDir(std::string("InteractiveTest.KeyShot") + (window ? "Window" : "Headless"));
    for (auto& e : fs::directory_iterator(dir)) fs::remove(e.path());
    auto script = writeScript("shot.txt", "0 key W down\n5 key F12 down\n5 screenshot " + (dir / "scripted.png").string() +
                                              "\n6 key F12 up\n");
    auto args = base(window);
    args.insert(args.end(), {"--frames", "6", "--script", script.string(), "--screenshot-dir", dir.string(), "--screenshot",
                             (dir / "final.png").string(), "--verify-screenshot", "--overlay"});
    auto r = runProgram(kDemo, args);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    // Every saved frame was re-read and equals the framebuffer (window) or frame target.
    EXPECT_NE(r.output.find(std::string("matches the ") + (window ? "window framebuffer" : "frame target")), std::string::npos)
        << r.output;
    fs::path keyed;
    for (auto& e : fs::directory_iterator(dir))
        if (std::regex_match(e.path().filename().string(), std::regex(R"(rtgi-\d{8}-\d{6}-\d{3}\.png)"))) keyed = e.path();
    ASSERT_FALSE(keyed.empty()) << "no rtgi-YYYYMMDD-HHMMSS-mmm.png in " << dir << "\n" << r.output;
    Image k, s, f;
    ASSERT_TRUE(loadPng(keyed, k));
    ASSERT_TRUE(loadPng(dir / "scripted.png", s));
    ASSERT_TRUE(loadPng(dir / "final.png", f));
    // Frame 5 is the last of six: the key's file, the script's and --screenshot's are one frame...
    auto same = compareImages(k, s, {.maxChannelDiff = 0, .maxFailingFraction = 0});
    EXPECT_TRUE(same.pass) << same.message;
    // ...except the overlay's fps text, which is measured; compare below the overlay.
    int differing = 0;
    for (int y = 120; y < k.height; ++y)
        for (int x = 0; x < k.width; ++x) differing += k.at(x, y)[0] != f.at(x, y)[0];
    EXPECT_EQ(differing, 0);
}

TEST(InteractiveTest, KeySavedFrameMatchesTheFramebufferHeadless) { keyShotMatches(false); }
TEST(InteractiveTest, KeySavedFrameMatchesTheWindowFramebuffer) {
    REQUIRE_DISPLAY();
    keyShotMatches(true);
}

TEST(InteractiveTest, BadScriptLineNamesFileAndLine) {
    auto script = writeScript("bad.txt", "0 key W down\n3 key Wubble down\n");
    auto r = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "2", "--script", script.string()});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(script.string() + ": line 2: unknown key name 'Wubble'"), std::string::npos) << r.output;
    for (const char* line : {"x key W down", "1 jump", "1 mouse 3", "1 button left sideways", "1 key W"}) {
        auto s = writeScript("bad2.txt", line);
        auto q = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "1", "--script", s.string()});
        EXPECT_EQ(q.exitCode, 1) << line;
        EXPECT_NE(q.output.find("bad2.txt: line 1: "), std::string::npos) << line << ": " << q.output;
    }
}

TEST(InteractiveTest, BadSceneFileExitsOneWithItsMessage) {
    const fs::path file = outputDir("InteractiveTest") / "bad-scene.json";
    std::ofstream(file) << R"({"builtin": "default", "ao": {"method": "hbao"}})";
    auto r = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "1", "--scene", file.string()});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(file.string() + ": /ao/method: unknown value 'hbao'"), std::string::npos) << r.output;
    std::ofstream(file, std::ios::trunc) << "{\"models\": [{\"path\": \"missing.obj\"}]}";
    r = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "1", "--scene", file.string()});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/models/0/path: file 'missing.obj' not found (searched: "), std::string::npos) << r.output;
}

TEST(InteractiveTest, ShippedSceneFilesRun) {
    // The small ones; the big interiors are parsed by rtgi_scene_tests.
    std::string absent;
    for (const char* name : {"default.json", "cornell-box.json", "md2-crowd.json"}) {
        auto r = runProgram(kDemo, {"--headless", "--size", "64x48", "--frames", "2", "--scene",
                                    (sourceDir() / "scenes" / name).string()});
        if (r.exitCode == 1 && r.output.find("not found") != std::string::npos) {
            absent += std::string("\n  ") + name + ": " + r.output;
            continue;
        }
        EXPECT_EQ(r.exitCode, 0) << name << ": " << r.output;
    }
    // The default scene file is the built-in scene: the same picture.
    const fs::path dir = outputDir("InteractiveTest");
    auto a = runProgram(kDemo, {"--headless", "--size", "96x64", "--frames", "3", "--screenshot", (dir / "builtin.png").string()});
    auto b = runProgram(kDemo, {"--headless", "--size", "96x64", "--frames", "3", "--scene", "default.json", "--screenshot",
                                (dir / "default-json.png").string()});
    ASSERT_EQ(a.exitCode, 0) << a.output;
    ASSERT_EQ(b.exitCode, 0) << "default.json is found along the data path (source tree scenes/)\n" << b.output;
    Image x, y;
    ASSERT_TRUE(loadPng(dir / "builtin.png", x));
    ASSERT_TRUE(loadPng(dir / "default-json.png", y));
    EXPECT_TRUE(compareImages(x, y, {.maxChannelDiff = 0, .maxFailingFraction = 0}).pass);
    // Last, so that everything that could run has been checked first.
    if (!absent.empty()) RTGI_SKIP_MISSING() << "scene data absent for:" << absent;
}

} // namespace
} // namespace rtgi::test
