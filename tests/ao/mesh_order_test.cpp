// A GPU mesh welded and reordered for the rasterizer (model/MeshOptimization.h) draws the
// picture the file's order draws: Sponza at 256x256 through EGL, once with each upload of
// the same model (a view the goldens do not take), G-buffer and final frame read back and compared pixel for pixel.
//
// Same triangles, same vertex values: a pixel may differ only where two triangles of one
// submesh cover it at the same depth, and then the one drawn first wins. Sponza has such
// coplanar overlaps in a few places; the bound below allows for them and nothing more.
#include <gtest/gtest.h>

#include <cmath>

#include "TestRenderer.h"
#include "model/ModelFactory.h"
#include "scene/CMesh.h"

namespace rtgi::test {
namespace {

// Pixels where any channel differs by more than `eps`.
double differingFraction(const FloatImage& a, const FloatImage& b, float eps) {
    if (a.pixels.size() != b.pixels.size() || a.pixels.empty()) return 1.0;
    std::size_t differ = 0;
    const auto channels = std::size_t(a.channels);
    for (std::size_t p = 0; p < a.pixels.size(); p += channels) {
        bool d = false;
        for (std::size_t c = 0; c < channels; ++c) d |= !(std::fabs(a.pixels[p + c] - b.pixels[p + c]) <= eps);
        differ += d;
    }
    return double(differ) / double(a.pixels.size() / channels);
}

TEST(MeshOrder, SponzaDrawsTheSamePicture) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    TestRenderer made("gl", 256, 256);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const C3DModel model = loadModel(path);
    auto optimised = CMesh::create(rig.device(), model, "sponza");
    auto asLoaded = CMesh::create(rig.device(), model, "sponza.as-loaded", {.optimize = false});
    EXPECT_LT(optimised->cpuVertices().size(), asLoaded->cpuVertices().size());
    EXPECT_EQ(optimised->triangleCount(), asLoaded->triangleCount());
    ASSERT_EQ(optimised->submeshes().size(), asLoaded->submeshes().size());
    for (std::size_t i = 0; i < optimised->submeshes().size(); ++i) {
        EXPECT_EQ(optimised->submeshes()[i].firstIndex, asLoaded->submeshes()[i].firstIndex);
        EXPECT_EQ(optimised->submeshes()[i].indexCount, asLoaded->submeshes()[i].indexCount);
        EXPECT_EQ(optimised->submeshes()[i].material.name, asLoaded->submeshes()[i].material.name);
    }
    CSceneNode& node = rig.scene().root().addChild("sponza");
    node.addEntity({.mesh = asLoaded});

    // From high in one corner of the atrium across to the far arcades' lower floor: walls,
    // columns, floor and drapes at many depths.
    const Bounds b = model.bounds();
    const glm::vec3 size = b.max - b.min;
    auto at = [&](float x, float y, float z) { return b.min + size * glm::vec3(x, y, z); };
    const float extent = std::max({size.x, size.y, size.z});
    rig.camera().setPerspective(glm::radians(70.0f), extent * 1e-3f, extent * 2.0f);
    rig.camera().lookAt(at(0.1f, 0.6f, 0.3f), at(0.8f, 0.15f, 0.6f));
    rig.scene().lights().push_back({.name = "key", .position = at(0.5f, 0.8f, 0.5f), .color = {1.0f, 0.95f, 0.85f},
                                    .intensity = 1.0f, .range = extent * 1.5f});
    const ao::AOSettings settings{.method = ao::AOMethod::SSAO, .samples = 16, .radius = 0.03f * glm::length(size)};

    rig.render(settings);
    const FloatImage depthA = rig.depth(), normalsA = rig.normals(), albedoA = rig.albedo();
    const Image frameA = toImage(rig.frameImage());
    node.entities()[0].mesh = optimised;
    rig.render(settings);
    const FloatImage depthB = rig.depth(), normalsB = rig.normals(), albedoB = rig.albedo();
    const Image frameB = toImage(rig.frameImage());

    // Coplanar overlaps in Sponza's file: measured 0.0 % of pixels here; the bound leaves
    // room for a driver that breaks depth ties differently, not for a moved triangle.
    constexpr double kMaxDiffering = 0.002;
    const double depth = differingFraction(depthA, depthB, 1e-6f * extent);
    const double normals = differingFraction(normalsA, normalsB, 1e-6f);
    const double albedo = differingFraction(albedoA, albedoB, 1e-6f);
    std::printf("differing pixels: depth %.4f %%, normals %.4f %%, albedo %.4f %%\n", depth * 100, normals * 100,
                albedo * 100);
    EXPECT_LE(depth, kMaxDiffering);
    EXPECT_LE(normals, kMaxDiffering);
    EXPECT_LE(albedo, kMaxDiffering);
    const CompareResult frame = compareImages(frameA, frameB, {.maxChannelDiff = 2, .maxFailingFraction = kMaxDiffering});
    EXPECT_TRUE(frame.pass) << frame.message;
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
