// rtgi-demo opens what rtgi-convert writes: a model converted to PLY, OFF and STL renders
// headless, on its own and through a scene file, and the picture shows the model.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "ImageCompare.h"
#include "RunProgram.h"
#include "TestData.h"

namespace rtgi::test {
namespace {

namespace fs = std::filesystem;

const std::string kDemo = rtgi::test::demoPath();
const std::string kConvert = rtgi::test::convertPath();

// The Cornell box: an interior, as the demo frames a single model (the camera inside it).
const char* kBox = "cornell-box/CornellBox-Original.obj";

fs::path convertBox(const fs::path& box, const fs::path& dir, const std::string& name) {
    const fs::path out = dir / name;
    auto r = runProgram(kConvert, {box.string(), out.string(), "--force", "--quiet"});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::exists(out)) << out;
    return out;
}

// A picture of nothing is one flat colour, the clear colour. The share of pixels that
// differ (by more than 8 in a channel) from the picture's most frequent colour.
double shareNotFlat(const Image& img) {
    std::map<std::uint32_t, std::size_t> count;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4)
        ++count[std::uint32_t(img.pixels[i]) | std::uint32_t(img.pixels[i + 1]) << 8 | std::uint32_t(img.pixels[i + 2]) << 16];
    const std::uint32_t common =
        std::max_element(count.begin(), count.end(), [](auto& a, auto& b) { return a.second < b.second; })->first;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < img.pixels.size(); i += 4) {
        bool same = true;
        for (int c = 0; c < 3; ++c)
            same = same && std::abs(int(img.pixels[i + std::size_t(c)]) - int((common >> (8 * c)) & 0xFF)) <= 8;
        differ += same ? 0 : 1;
    }
    return double(differ) / double(img.pixels.size() / 4);
}

Image renderScene(const fs::path& scene, const fs::path& png) {
    fs::remove(png);
    auto r = runProgram(kDemo, {"--headless", "--size", "128x96", "--frames", "2", "--scene", scene.string(),
                                "--screenshot", png.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    Image img;
    EXPECT_TRUE(loadPng(png, img)) << "no screenshot at " << png << "\n" << r.output;
    return img;
}

TEST(DemoFormatsTest, OpensAPlyWrittenByRtgiConvert) {
    const auto box = sceneFile(kBox);
    if (!box) RTGI_SKIP_MISSING() << kBox << " not under " << scenesDir();
    const fs::path dir = outputDir("DemoFormatsTest");
    const fs::path ply = convertBox(*box, dir, "box.ply");
    const Image img = renderScene(ply, dir / "ply.png");
    ASSERT_EQ(img.width, 128);
    // Walls, boxes and their shading fill the view.
    EXPECT_GT(shareNotFlat(img), 0.2);
}

TEST(DemoFormatsTest, SceneFileWithPlyOffAndStlModelsLoads) {
    const auto box = sceneFile(kBox);
    if (!box) RTGI_SKIP_MISSING() << kBox << " not under " << scenesDir();
    const fs::path dir = outputDir("DemoFormatsTest");
    convertBox(*box, dir, "box.ply");
    convertBox(*box, dir, "box.off");
    convertBox(*box, dir, "box.stl");
    const fs::path scene = dir / "three.json";
    std::ofstream(scene) << R"({"models": [{"path": "box.ply"}, {"path": "box.off", "translate": [3, 0, 0]},
                                           {"path": "box.stl", "translate": [-3, 0, 0]}]})";
    const Image img = renderScene(scene, dir / "three.png");
    ASSERT_EQ(img.width, 128);
    EXPECT_GT(shareNotFlat(img), 0.2);
}

TEST(DemoFormatsTest, UnreadableFormatInASceneFileIsNamed) {
    const fs::path dir = outputDir("DemoFormatsTest");
    std::ofstream(dir / "box.xyz") << "not a model";
    const fs::path scene = dir / "bad.json";
    std::ofstream(scene) << R"({"models": [{"path": "box.xyz"}]})";
    auto r = runProgram(kDemo, {"--headless", "--size", "32x32", "--frames", "1", "--scene", scene.string()});
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("/models/0/path: 'box.xyz' is not a model format rtgi reads"), std::string::npos) << r.output;
}

} // namespace
} // namespace rtgi::test
