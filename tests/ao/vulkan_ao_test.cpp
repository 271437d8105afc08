// One AO technique end to end on the Vulkan backend: SSAO (with and without its blur) on the
// Cornell box, rendered by the engine's offscreen renderer on GL and on Vulkan from the same
// shaders, and the two AO images compared within the AO goldens' tolerance
// (GoldenTolerances.h). The scene has no point lights: with any, Mesa 22.3's lavapipe crashes
// in its own code on composite.frag's light loop (GL's llvmpipe compiles the same GLSL fine;
// see backends/vulkan/VulkanDriver.h), and the AO image does not depend on the lights.
#include <gtest/gtest.h>

#include "AOTestCases.h"
#include "GoldenTolerances.h"
#include "model/ModelFactory.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

// The AO image of golden_test.cpp's Cornell view (which adds a light; the AO image does not see it).
Image cornellAo(const std::string& backend, const AOSettings& settings, const std::filesystem::path& scene,
                std::uint32_t size) {
    TestRenderer made(backend, size, size);
    if (!made) throw Error(made.skipReason);
    COffscreenRenderer& rig = *made;
    rig.add(loadModel(scene), "cornell");
    rig.camera().setPerspective(glm::radians(60.0f), 0.01f, 20.0f);
    rig.camera().lookAt({0.0f, 1.0f, 3.0f}, {0.0f, 0.9f, 0.0f});
    rig.scene().lights().clear();
    rig.scene().ambientStrength = 0.5f;
    rig.render(settings, 0.0, 2);
    EXPECT_EQ(rig.device().validation().count(), 0u) << backend;
    return toImage(rig.aoImage());
}

TEST(VulkanAO, SSAOMatchesGLOnTheCornellBox) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    for (bool blur : {false, true}) {
        SCOPED_TRACE(blur ? "ssao-blur" : "ssao");
        const AOSettings s{.method = AOMethod::SSAO, .samples = 16, .radius = 0.3f, .strength = 1.0f, .blur = blur,
                           .parameters = {{"falloff", 1.0f}}};
        Image gl;
        try {
            gl = cornellAo("gl", s, path, 128);
        } catch (const Error& e) {
            RTGI_SKIP_MISSING() << e.what();
        }
        const Image vk = cornellAo("vulkan", s, path, 128);
        const CompareResult r = compareOcclusion(vk, gl, golden::kAoOnly);
        EXPECT_TRUE(r.pass) << r.message;
        std::cout << "[vulkan-vs-gl] " << r.message << "\n";
        // Not a blank picture on both: the box's corners and edges are occluded (about 6.5
        // levels of 255 on average, the two backends alike).
        double occlusion = 0.0;
        for (std::size_t i = 0; i < vk.pixels.size(); i += 4) occlusion += 255 - vk.pixels[i];
        EXPECT_GT(occlusion / double(vk.pixels.size() / 4), 3.0) << "mean occlusion in 8-bit levels";
    }
}

// The same method against GL's own golden AO images (tests/golden/ao, 256x256 through EGL),
// within the tolerance GL's renders are held to.
TEST(VulkanAO, SSAOPassesGLsGoldensOnTheCornellBox) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    for (bool blur : {false, true}) {
        const std::string name = blur ? "ssao-blur" : "ssao";
        SCOPED_TRACE(name);
        const AOSettings s{.method = AOMethod::SSAO, .samples = 16, .radius = 0.3f, .strength = 1.0f, .blur = blur,
                           .parameters = {{"falloff", 1.0f}}};
        const Image vk = cornellAo("vulkan", s, path, 256);
        const auto r = compareOcclusionToGolden(vk, goldenPath("ao/cornell-" + name + "-ao.png"),
                                                outputDir("VulkanAO.cornell"), golden::kAoOnly);
        EXPECT_TRUE(r.pass) << r.message;
        std::cout << "[golden] " << r.message << "\n";
    }
}

} // namespace
} // namespace rtgi::test
