// Culling and draw order change no pixel: Sponza from inside (where most of the
// atrium is behind or beside the camera) and the Cornell box, through GL on EGL, each
// rendered with the G-buffer's frustum culling on and off and in every DrawOrder; the final frame,
// the AO buffer, depth and normals read back and compared exactly. Screen-space AO reads
// only the G-buffer, so what the frustum cannot hold never reaches a pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <iostream>

#include "TestRenderer.h"
#include "model/ModelFactory.h"
#include "scene/CMesh.h"

namespace rtgi::test {
namespace {

struct Readbacks {
    CImage frame;
    FloatImage occlusion, depth, normals;
};

Readbacks renderWith(COffscreenRenderer& rig, const ao::AOSettings& settings, bool cull, DrawOrder order) {
    rig.ao().frustumCulling = cull;
    rig.ao().drawOrder = order;
    rig.render(settings, 0.0, 2);
    return {rig.frameImage(), rig.occlusion(), rig.depth(), rig.normals()};
}

// Bit for bit: a float compared as its bits, so NaN == NaN and -0 != +0 would show.
std::size_t differing(const std::vector<float>& a, const std::vector<float>& b) {
    if (a.size() != b.size()) return std::max(a.size(), b.size());
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) n += std::memcmp(&a[i], &b[i], sizeof(float)) != 0;
    return n;
}

void expectSame(const Readbacks& a, const Readbacks& b, const std::string& what) {
    SCOPED_TRACE(what);
    ASSERT_EQ(a.frame.pixels.size(), b.frame.pixels.size());
    std::size_t frame = 0;
    for (std::size_t i = 0; i < a.frame.pixels.size(); ++i) frame += a.frame.pixels[i] != b.frame.pixels[i];
    EXPECT_EQ(frame, 0u) << "frame bytes differ";
    EXPECT_EQ(differing(a.occlusion.pixels, b.occlusion.pixels), 0u) << "AO differs";
    EXPECT_EQ(differing(a.depth.pixels, b.depth.pixels), 0u) << "depth differs";
    EXPECT_EQ(differing(a.normals.pixels, b.normals.pixels), 0u) << "normals differ";
}

// Renders culled and not, in every order, and compares with everything drawn in submitted
// order; returns the stats of the culled frame by material.
DrawStats compareAll(COffscreenRenderer& rig, const ao::AOSettings& settings) {
    const Readbacks plain = renderWith(rig, settings, false, DrawOrder::Submitted);
    const DrawStats all = rig.scene().lastDrawStats();
    expectSame(plain, renderWith(rig, settings, true, DrawOrder::Submitted), "culled");
    const DrawStats culled = rig.scene().lastDrawStats();
    expectSame(plain, renderWith(rig, settings, false, DrawOrder::Material), "by material");
    expectSame(plain, renderWith(rig, settings, true, DrawOrder::FrontToBack), "culled, near first");
    const DrawStats nearFirst = rig.scene().lastDrawStats();
    expectSame(plain, renderWith(rig, settings, true, DrawOrder::Material), "culled, by material");
    EXPECT_EQ(rig.device().validation().count(), 0u);
    EXPECT_LE(culled.triangles, all.triangles);
    const DrawStats s = rig.scene().lastDrawStats();
    std::cout << "[culling] drew " << s.submeshes << " of " << s.submeshes + s.culledSubmeshes << " submeshes, " << s.triangles
              << " of " << all.triangles << " triangles in " << s.draws << " draws (" << s.culledChunks
              << " chunks culled inside them); texture changes " << culled.textureChanges << " in load order, "
              << s.textureChanges << " by material; near first: " << nearFirst.draws << " draws, "
              << nearFirst.textureChanges << " texture changes\n";
    EXPECT_EQ(nearFirst.triangles, s.triangles);
    EXPECT_EQ(nearFirst.submeshes, s.submeshes);
    return s;
}

TEST(CullingRender, SponzaFromInsideIsUnchanged) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    TestRenderer made("gl", 256, 256);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const C3DModel model = loadModel(path);
    rig.add(model, "sponza");
    const Bounds b = model.bounds();
    const glm::vec3 size = b.max - b.min, centre = (b.min + b.max) * 0.5f;
    const float extent = std::max({size.x, size.y, size.z});
    rig.scene().lights().push_back({.name = "key", .position = centre + glm::vec3(0, size.y * 0.3f, 0),
                                   .color = {1.0f, 0.95f, 0.85f}, .intensity = 1.0f, .range = extent * 1.5f});
    rig.camera().setPerspective(glm::radians(60.0f), extent * 1e-3f, extent * 2.0f);
    const ao::AOSettings ssao{.method = ao::AOMethod::SSAO, .samples = 16, .radius = 0.03f * glm::length(size)};
    // Along the atrium from one end (as the AO goldens look), and across it from the middle
    // towards a wall, where the arcade behind and the ends beside are out of view.
    const glm::vec3 along = size.x >= size.z ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
    const glm::vec3 across = glm::vec3(along.z, 0, along.x);
    const struct {
        glm::vec3 eye, target;
    } views[] = {{centre - along * (0.4f * extent) + glm::vec3(0, -size.y * 0.25f, 0),
                  centre + along * (0.4f * extent) + glm::vec3(0, -size.y * 0.2f, 0)},
                 {centre + glm::vec3(0, -size.y * 0.3f, 0), centre + across * extent + glm::vec3(0, -size.y * 0.3f, 0)}};
    std::size_t culledSomewhere = 0;
    for (const auto& v : views) {
        rig.camera().lookAt(v.eye, v.target);
        const DrawStats s = compareAll(rig, ssao);
        culledSomewhere += s.culledSubmeshes + s.culledChunks;
        EXPECT_GT(s.triangles, 0u);
    }
    EXPECT_GT(culledSomewhere, 0u) << "the views cull nothing: the test proves nothing";
}

TEST(CullingRender, CornellBoxIsUnchanged) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    TestRenderer made("gl", 128, 128);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const C3DModel model = loadModel(path);
    rig.add(model, "cornell");
    rig.scene().lights().push_back({.name = "ceiling", .position = {0.0f, 1.85f, 0.0f}, .color = {1.0f, 0.95f, 0.85f},
                                   .intensity = 1.0f, .range = 5.0f});
    rig.camera().setPerspective(glm::radians(60.0f), 0.01f, 20.0f);
    // Close to the tall box, so the room's other parts fall outside.
    rig.camera().lookAt({0.3f, 0.6f, 0.9f}, {-0.4f, 0.6f, -0.3f});
    compareAll(rig, {.method = ao::AOMethod::SSAO, .samples = 16, .radius = 0.3f});
}

} // namespace
} // namespace rtgi::test
