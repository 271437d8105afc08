// Golden images of every AO method on the Cornell box and Sponza, 256x256 through EGL
// (Mesa llvmpipe): the AO-only picture (visibility 1 - occlusion as 8-bit grey) and the
// final Phong frame, compared with tests/golden/ao/<scene>-<method>-{ao,frame}.png within
// the tolerances of GoldenTolerances.h (which says why each is what it is). The same views
// rendered on Vulkan (lavapipe here) are held to the same files and the same tolerances:
// one set of goldens for every backend.
#include <gtest/gtest.h>

#include <iostream>

#include "AOTestCases.h"
#include "GoldenTolerances.h"
#include "model/ModelFactory.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

struct GoldenMethod {
    const char* name;
    AOSettings settings;
};

// Every value that shapes the image is pinned, strength and the fitted parameters included,
// so the goldens stay what they are when rtgi-tradeoff's fit moves the defaults.
std::vector<GoldenMethod> methods(float radius) {
    return {
        {"none", {.method = AOMethod::None, .radius = radius, .strength = 1.0f}},
        {"ssao", {.method = AOMethod::SSAO, .samples = 16, .radius = radius, .strength = 1.0f, .parameters = {{"falloff", 1.0f}}}},
        {"ssao-blur", {.method = AOMethod::SSAO, .samples = 16, .radius = radius, .strength = 1.0f, .blur = true, .parameters = {{"falloff", 1.0f}}}},
        {"haao-near", {.method = AOMethod::HAAONear, .samples = 64, .radius = radius, .strength = 1.0f}},
        {"haao-far", {.method = AOMethod::HAAOFar, .samples = 64, .radius = radius, .strength = 1.0f, .parameters = {{"epsilon", 0.05f}}}},
        {"haao", {.method = AOMethod::HAAOCombined, .samples = 64, .radius = radius, .strength = 1.0f, .parameters = {{"epsilon", 0.05f}}}},
        {"gtao", {.method = AOMethod::GTAO, .samples = 16, .radius = radius, .strength = 1.0f, .denoise = false, .temporal = false,
                  .parameters = {{"slices", 2.0f}, {"falloffRange", 0.3f}, {"thinOccluder", 0.0f}, {"radiusMultiplier", 1.0f}, {"finalPower", 1.0f}}}},
        {"bitmask", {.method = AOMethod::Bitmask, .samples = 16, .radius = radius, .strength = 1.0f, .denoise = false, .temporal = false,
                     .parameters = {{"slices", 2.0f}, {"thickness", 0.4f}, {"radiusMultiplier", 1.0f}, {"finalPower", 1.0f}}}},
    };
}

void renderAndCompare(COffscreenRenderer& rig, const std::string& suite, const std::string& scene, float radius) {
    for (const GoldenMethod& m : methods(radius)) {
        SCOPED_TRACE(scene + " " + m.name);
        rig.render(m.settings, 0.0, 2);
        const std::string base = scene + "-" + m.name;
        const auto dir = outputDir(suite + "." + scene);
        const bool none = m.settings.method == AOMethod::None;
        auto frame = compareToGolden(toImage(rig.frameImage()), goldenPath("ao/" + base + "-frame.png"), dir,
                                     none ? golden::kFrameNoAo : golden::kFrame);
        EXPECT_TRUE(frame.pass) << frame.message;
        std::cout << "[golden] " << frame.message << "\n";
        if (!none) {
            auto ao = compareOcclusionToGolden(toImage(rig.aoImage()), goldenPath("ao/" + base + "-ao.png"), dir, golden::kAoOnly);
            EXPECT_TRUE(ao.pass) << ao.message;
            std::cout << "[golden] " << ao.message << "\n";
        }
        EXPECT_EQ(rig.device().validation().count(), 0u);
    }
}

// The suite's name names the failure output's folder (build/test-output/<suite>.<scene>).
void cornellBox(const std::string& backend, const std::string& suite) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    TestRenderer made(backend, 256, 256);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const C3DModel model = loadModel(path);
    rig.add(model, "cornell");
    // Looking in through the open front, a little above the boxes' tops.
    rig.camera().setPerspective(glm::radians(60.0f), 0.01f, 20.0f);
    rig.camera().lookAt({0.0f, 1.0f, 3.0f}, {0.0f, 0.9f, 0.0f});
    rig.scene().lights().push_back({.name = "ceiling", .position = {0.0f, 1.85f, 0.0f}, .color = {1.0f, 0.95f, 0.85f},
                                   .intensity = 1.0f, .range = 5.0f});
    rig.scene().ambientStrength = 0.5f;
    renderAndCompare(rig, suite, "cornell", 0.3f);
}

void sponza(const std::string& backend, const std::string& suite) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    TestRenderer made(backend, 256, 256);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const C3DModel model = loadModel(path);
    rig.add(model, "sponza");
    // Inside the atrium, along its length, looking at the far arcades (as rtgi-demo does).
    const Bounds b = model.bounds();
    const glm::vec3 size = b.max - b.min, centre = (b.min + b.max) * 0.5f;
    const float extent = std::max({size.x, size.y, size.z});
    const bool alongX = size.x >= size.z;
    const glm::vec3 axis = alongX ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    const float half = (alongX ? size.x : size.z) * 0.4f;
    rig.camera().setPerspective(glm::radians(60.0f), extent * 1e-3f, extent * 2.0f);
    rig.camera().lookAt(centre - axis * half + glm::vec3(0, -size.y * 0.25f, 0),
                      centre + axis * half + glm::vec3(0, -size.y * 0.2f, 0));
    rig.scene().lights().push_back({.name = "key", .position = centre + glm::vec3(0, size.y * 0.3f, 0),
                                   .color = {1.0f, 0.95f, 0.85f}, .intensity = 1.0f, .range = extent * 1.5f});
    rig.scene().ambientStrength = 0.5f;
    renderAndCompare(rig, suite, "sponza", 0.03f * glm::length(size));
}

TEST(AOGolden, CornellBox) { cornellBox("gl", "AOGolden"); }
TEST(AOGolden, Sponza) { sponza("gl", "AOGolden"); }

TEST(AOGoldenOnVulkan, CornellBox) { cornellBox("vulkan", "AOGoldenOnVulkan"); }
TEST(AOGoldenOnVulkan, Sponza) { sponza("vulkan", "AOGoldenOnVulkan"); }

} // namespace
} // namespace rtgi::test
