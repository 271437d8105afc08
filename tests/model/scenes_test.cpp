// The real scenes: their known triangle counts, textures resolving, summaries.
#include <gtest/gtest.h>

#include "TestData.h"
#include "model/Image.h"
#include "model/ModelFactory.h"

using namespace rtgi;

namespace {
void expectAllTexturesFound(const C3DModel& m) {
    EXPECT_FALSE(m.textures.empty());
    for (const auto& t : m.textures) EXPECT_TRUE(t.found()) << t.name;
}
} // namespace

TEST(Scenes, Sponza) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    C3DModel m = loadModel(path);
    EXPECT_EQ(m.triangleCount(), 66450u);
    expectAllTexturesFound(m);
    // Sponza's MTL names SP_LUK.JPG, the file is sp_luk.JPG: found case-insensitively.
    bool sawCase = false;
    for (auto& t : m.textures) sawCase |= t.name == "SP_LUK.JPG" && t.path.filename() == "sp_luk.JPG";
    EXPECT_TRUE(sawCase);
    CImage img = loadImage(m.textures[0].path);
    EXPECT_FALSE(img.fallback);
    EXPECT_GT(img.width, 0);
}

TEST(Scenes, SibenikObj) {
    RTGI_REQUIRE_SCENE(path, "sibenik/sibenik.obj");
    C3DModel m = loadModel(path);
    EXPECT_EQ(m.triangleCount(), 75284u);
    expectAllTexturesFound(m);
}

TEST(Scenes, Sibenik3ds) {
    RTGI_REQUIRE_SCENE(path, "sibenik-3ds/sibenik.3DS");
    C3DModel m = loadModel(path);
    EXPECT_EQ(m.triangleCount(), 80479u);
    EXPECT_EQ(m.materials.size(), 18u);
    EXPECT_EQ(m.meshes.size(), 18u);
    EXPECT_EQ(m.cameras.size(), 1u);
    // Stable summary, for tools and regression. The vertex count pins the dedupe: the
    // per-3DS-vertex chains compare normal bits exactly, so every corner must sum its star
    // in one order (corners with equal smoothing sets then get bit-equal normals and share
    // a vertex) and a lookup must find every vertex it made; either slip adds vertices.
    EXPECT_EQ(m.summary().substr(0, 80), "3ds: 18 meshes, 80479 triangles, 102912 vertices, 18 materials, 3 textures, 1 fr");
}

TEST(Scenes, CornellBoxes) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    C3DModel m = loadModel(path);
    EXPECT_GT(m.triangleCount(), 0u);
    auto a = m.renderArrays();
    EXPECT_EQ(a.indices.size(), m.triangleCount() * 3);
    EXPECT_EQ(a.ranges.size(), m.meshes.size());
}
