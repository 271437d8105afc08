// The AO techniques end to end on the Vulkan backend: the Cornell box rendered by the engine's
// offscreen renderer on GL and on Vulkan from the same shaders, and the two pictures compared
// within the AO goldens' tolerances (GoldenTolerances.h): SSAO's AO image at 128x128 and
// against GL's goldens at 256x256, then every technique and the passes around them (blur,
// denoise, temporal accumulation, half resolution, the composite's options), AO image and
// lit frame, under two point lights. (golden_test.cpp holds the lit frames of both backends
// to the golden files.)
#include <gtest/gtest.h>

#include "AOTestCases.h"
#include "GoldenTolerances.h"
#include "model/ModelFactory.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

// The AO image of golden_test.cpp's Cornell view, without its light (the AO image does not see it).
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

struct Rendered {
    Image frame, ao;
};

// The Cornell view under two point lights: with two or more, composite.frag's light loop is a
// loop in the compiled shader (one light is unrolled away), which is where lavapipe 22.3 has
// crashed. `frames` frames, so temporal accumulation has a history.
Rendered cornellLit(const std::string& backend, const AOSettings& settings, const std::filesystem::path& scene, int frames) {
    TestRenderer made(backend, 128, 128);
    if (!made) throw Error(made.skipReason);
    COffscreenRenderer& rig = *made;
    rig.add(loadModel(scene), "cornell");
    rig.camera().setPerspective(glm::radians(60.0f), 0.01f, 20.0f);
    rig.camera().lookAt({0.0f, 1.0f, 3.0f}, {0.0f, 0.9f, 0.0f});
    rig.scene().lights().push_back({.name = "ceiling", .position = {0.0f, 1.85f, 0.0f}, .color = {1.0f, 0.95f, 0.85f},
                                   .intensity = 1.0f, .range = 5.0f});
    rig.scene().lights().push_back({.name = "low", .position = {0.4f, 0.6f, 0.6f}, .color = {0.6f, 0.7f, 1.0f},
                                   .intensity = 0.8f, .range = 2.0f});
    rig.scene().ambientStrength = 0.5f;
    rig.render(settings, 0.0, frames);
    EXPECT_EQ(rig.device().validation().count(), 0u) << backend;
    return {toImage(rig.frameImage()), settings.method == AOMethod::None ? Image() : toImage(rig.aoImage())};
}

struct TechniqueCase {
    const char* name;
    AOSettings settings;
    int frames = 2;
};
void PrintTo(const TechniqueCase& c, std::ostream* os) { *os << c.name; }

class VulkanMatchesGL : public ::testing::TestWithParam<TechniqueCase> {};

TEST_P(VulkanMatchesGL, FrameAndAO) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    const TechniqueCase& c = GetParam();
    Rendered gl;
    try {
        gl = cornellLit("gl", c.settings, path, c.frames);
    } catch (const Error& e) {
        RTGI_SKIP_MISSING() << e.what();
    }
    const Rendered vk = cornellLit("vulkan", c.settings, path, c.frames);
    const CompareResult frame = compareImages(vk.frame, gl.frame, golden::kFrame);
    EXPECT_TRUE(frame.pass) << "frame: " << frame.message;
    std::cout << "[vulkan-vs-gl] frame: " << frame.message << "\n";
    if (c.settings.method == AOMethod::None) return;
    const CompareResult ao = compareOcclusion(vk.ao, gl.ao, golden::kAoOnly);
    EXPECT_TRUE(ao.pass) << "ao: " << ao.message;
    std::cout << "[vulkan-vs-gl] ao: " << ao.message << "\n";
}

AOSettings raw(AOMethod method, int samples, float radius = 0.3f) {
    return {.method = method, .samples = samples, .radius = radius, .strength = 1.0f, .blur = false, .denoise = false,
            .temporal = false};
}
AOSettings with(AOSettings s, void (*change)(AOSettings&)) {
    change(s);
    return s;
}

INSTANTIATE_TEST_SUITE_P(
    Techniques, VulkanMatchesGL,
    ::testing::Values(
        TechniqueCase{"none", raw(AOMethod::None, 1)},
        TechniqueCase{"ssao_blur_all_light_multibounce",
                      with(raw(AOMethod::SSAO, 16), [](AOSettings& s) { s.blur = true, s.aoOnAllLight = true, s.multiBounce = true; })},
        TechniqueCase{"ssao_half_resolution", with(raw(AOMethod::SSAO, 16), [](AOSettings& s) { s.halfResolution = true; })},
        TechniqueCase{"haao", raw(AOMethod::HAAOCombined, 64)},
        TechniqueCase{"gtao", raw(AOMethod::GTAO, 16)},
        TechniqueCase{"gtao_denoise", with(raw(AOMethod::GTAO, 16), [](AOSettings& s) { s.denoise = true; })},
        TechniqueCase{"gtao_temporal", with(raw(AOMethod::GTAO, 16), [](AOSettings& s) { s.temporal = true; }), 8},
        TechniqueCase{"bitmask", raw(AOMethod::Bitmask, 16)},
        TechniqueCase{"ssrt", raw(AOMethod::SSRT, 8)},
        TechniqueCase{"rtao", raw(AOMethod::RTAO, 4)},
        TechniqueCase{"rtao_denoise_temporal",
                      with(raw(AOMethod::RTAO, 4), [](AOSettings& s) { s.denoise = true, s.temporal = true; }), 8},
        TechniqueCase{"hybrid", raw(AOMethod::Hybrid, 4)}),
    [](const ::testing::TestParamInfo<TechniqueCase>& param) { return std::string(param.param.name); });

} // namespace
} // namespace rtgi::test
