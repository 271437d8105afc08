// The offscreen renderer as its header teaches it: a scene framed from its bounds, one AO
// frame, the picture written to a file; and its readbacks in file order (top row first).
#include <gtest/gtest.h>

#include <algorithm>

#include "AOTestCases.h"
#include "app/ImageFile.h"
#include "scene/SceneFraming.h"

namespace rtgi::test {
namespace {

TEST(COffscreenRenderer, FramedSceneRendersAndWritesAnOpaquePicture) {
    TestRenderer made("gl", 64, 48);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& r = *made;
    r.add(makeBox({1, 1, 1}), {0, 0.5f, 0});
    r.add(makePlane(4, 4, 1));
    Bounds b;
    b.add({-2, 0, -2});
    b.add({2, 1, 2});
    const SceneFraming f = frameScene(b);
    r.camera().setPerspective(glm::radians(60.0f), f.nearPlane, f.farPlane);
    r.camera().lookAt(f.centre + glm::vec3(0, f.extent * 0.5f, f.extent), f.centre);
    r.scene().lights().push_back({.position = f.centre + glm::vec3(0, f.size.y * 3, 0), .range = 2 * f.extent});
    r.render({.method = ao::AOMethod::SSAO, .radius = f.aoRadius}, 0.0, 2);
    const std::filesystem::path file = outputDir("COffscreenRenderer") / "framed.png";
    r.writeFrame(file);
    int w = 0, h = 0;
    std::vector<std::uint8_t> px;
    readImageRGBA8(file, w, h, px);
    ASSERT_EQ(w, 64);
    ASSERT_EQ(h, 48);
    const CImage frame = r.frameImage();
    for (std::size_t i = 0; i < px.size(); ++i) {
        ASSERT_EQ(px[i], i % 4 == 3 ? 255 : frame.pixels[i]) << "byte " << i;
    }
    const FloatImage a = r.occlusion();
    float most = 0;
    for (float v : a.pixels) most = std::max(most, v);
    EXPECT_GT(most, 0.1f) << "where the box meets the floor there is occlusion";
    EXPECT_EQ(r.device().validation().count(), 0u);
}

// A floor seen with the camera level above it fills only the lower half of the picture:
// in the readbacks (rows top first) the last row has a surface and the first row none.
TEST(COffscreenRenderer, ReadbacksAreTopRowFirst) {
    TestRenderer made("gl", 32, 32);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& r = *made;
    r.add(makePlane(100, 100, 1));
    r.camera().setPerspective(glm::radians(60.0f), 0.1f, 500.0f);
    r.camera().lookAt({0, 1, 0}, {0, 1, -10});
    r.render({.method = ao::AOMethod::SSAO, .radius = 0.5f});
    const FloatImage depth = r.depth();
    ASSERT_EQ(depth.width, 32);
    ASSERT_EQ(depth.height, 32);
    EXPECT_GT(depth.at(16, 31), 0.0f) << "the bottom row sees the floor";
    EXPECT_EQ(depth.at(16, 0), 0.0f) << "the top row sees the sky";
    const FloatImage normals = r.normals();
    ASSERT_EQ(normals.channels, 4);
    EXPECT_GT(normals.at(16, 31, 1), 0.9f) << "the floor's eye-space normal points up";
    const FloatImage albedo = r.albedo();
    EXPECT_EQ(albedo.pixels.size(), std::size_t(32 * 32 * 4));
    const CImage frame = r.frameImage();
    const render::ClearColor bg = r.ao().background;
    EXPECT_NEAR(frame.pixels[2], bg.b * 255.0f, 2.0f) << "the top-left pixel is the background";
    EXPECT_EQ(r.device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
