// The G-buffer's culling and draw order, counted where the draws arrive: a null device
// whose driver logs every indexed draw (RecordingDriver.h), under the whole AO frame
// (CAORenderer through COffscreenRenderer), so the frustum the renderer passes is the one
// tested. A mesh wholly outside the view, beside, behind or past an orthographic camera's
// side issues no draw; one across the edge draws; an item's transform moves its box; of a
// large mesh only the chunks in view draw; sorting by material issues the same draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include <glm/gtc/matrix_transform.hpp>

#include "RecordingDriver.h"
#include "Writers.h"
#include "app/COffscreenRenderer.h"
#include "model/CMd2Model.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi::test {
namespace {

class Culling : public ::testing::Test {
protected:
    void SetUp() override {
        device_ = RecordingDriver::makeDevice(64, 64, log_);
        rig_ = std::make_unique<COffscreenRenderer>(*device_, OffscreenOptions{.backend = "null", .width = 64, .height = 64});
        camera().setPerspective(glm::radians(90.0f), 1.0f, 100.0f);
        camera().lookAt({0, 0, 0}, {0, 0, -1});   // |x|, |y| <= depth in view
    }
    void TearDown() override {
        rig_.reset();
        device_.reset();
    }

    CCamera& camera() { return rig_->camera(); }
    CDefaultSceneManager& scene() { return rig_->scene(); }
    ao::CAORenderer& ao() { return rig_->ao(); }
    CSceneNode& addBox(const glm::vec3& at, const glm::vec3& size = glm::vec3(1)) { return rig_->add(makeBox(size), at); }

    // The indexed (scene) draws of one frame.
    std::vector<RecordedDraw> frame() {
        log_->draws.clear();
        rig_->render({.method = ao::AOMethod::None});
        return log_->draws;
    }

    std::unique_ptr<render::CRenderDevice> device_;
    RecordingDriver* log_ = nullptr;
    std::unique_ptr<COffscreenRenderer> rig_;
};

TEST_F(Culling, MeshWhollyOutsideTheFrustumIssuesNoDraw) {
    addBox({30, 0, -10});   // right of x = 10 at depth 10
    EXPECT_TRUE(frame().empty());
    EXPECT_EQ(scene().lastDrawStats().culledSubmeshes, 1u);
    EXPECT_EQ(scene().lastDrawStats().draws, 0u);
    // The same scene unculled draws it, and so does a camera turned towards it.
    ao().frustumCulling = false;
    EXPECT_EQ(frame().size(), 1u);
    ao().frustumCulling = true;
    camera().lookAt({0, 0, 0}, {30, 0, -10});
    EXPECT_EQ(frame().size(), 1u);
    EXPECT_EQ(scene().lastDrawStats().submeshes, 1u);
    EXPECT_EQ(scene().lastDrawStats().triangles, 12u);
}

TEST_F(Culling, MeshAcrossTheFrustumEdgeDraws) {
    addBox({10.5f, 0, -10});   // crosses x = 10
    const auto draws = frame();
    ASSERT_EQ(draws.size(), 1u);
    EXPECT_EQ(draws[0].indexCount, 36u);
    EXPECT_EQ(scene().lastDrawStats().culledSubmeshes, 0u);
}

TEST_F(Culling, MeshBehindTheCameraIssuesNoDraw) {
    addBox({0, 0, 10});
    addBox({0, 0, 30}, {40, 40, 1});   // wide, in the frustum's mirror image behind the eye
    EXPECT_TRUE(frame().empty());
    EXPECT_EQ(scene().lastDrawStats().culledSubmeshes, 2u);
    addBox({0, 0, 0}, glm::vec3(5));   // around the eye: in view
    EXPECT_EQ(frame().size(), 1u);
}

TEST_F(Culling, OrthographicCamera) {
    camera().setOrtho(10.0f, 0.1f, 50.0f);   // |x|, |y| <= 5
    addBox({3, 0, -10});
    addBox({0, 7, -40});    // beyond the top at any depth
    addBox({5.2f, 0, -45}); // across the side
    addBox({0, 0, -60});    // beyond far
    EXPECT_EQ(frame().size(), 2u);
    EXPECT_EQ(scene().lastDrawStats().culledSubmeshes, 2u);
}

TEST_F(Culling, TheItemsTransformMovesItsBox) {
    // Built 10 in front of the origin along +z, then the node turned half round: it is in
    // view only through the rotation (untransformed it would be behind the camera).
    MeshData behind;
    behind.append(makeBox({1, 1, 1}), glm::translate(glm::mat4(1.0f), {0, 0, 10}));
    CSceneNode& node = scene().root().addChild("turned");
    node.addEntity({.mesh = rig_->mesh(behind, "turned")});
    EXPECT_TRUE(frame().empty());
    node.setRotation(glm::angleAxis(glm::radians(180.0f), glm::vec3(0, 1, 0)));
    EXPECT_EQ(frame().size(), 1u);
    // Scaled: a unit box at x = 18 stretched 20 times along x (8..28) reaches into view;
    // 3 times (16.5..19.5) does not.
    node.setRotation(glm::quat(1, 0, 0, 0));
    CSceneNode& stretched = addBox({18, 0, -10});
    stretched.setScale({20, 1, 1});
    EXPECT_EQ(frame().size(), 1u);
    stretched.setScale({3, 1, 1});
    EXPECT_TRUE(frame().empty());
}

TEST_F(Culling, OnlyChunksInViewDrawMergedIntoRuns) {
    // A 40 x 40 floor of 64 x 64 tiles (8,192 triangles, 32 chunks of two rows each),
    // seen from above its middle looking along +z: the chunks behind the camera drop, the
    // rest draw as few runs.
    rig_->add(makePlane(40, 40, 64), {0, -1, 0});
    camera().lookAt({0, 1, 0}, {0, -1, 20});
    const auto draws = frame();
    const DrawStats& s = scene().lastDrawStats();
    const std::uint32_t chunkIndices = CMesh::kChunkTriangles * 3;
    std::size_t triangles = 0;
    for (const auto& d : draws) {
        EXPECT_EQ(d.firstIndex % chunkIndices, 0u) << "a run starts on a chunk";
        triangles += d.indexCount / 3;
    }
    EXPECT_EQ(triangles, s.triangles);
    EXPECT_GT(s.culledChunks, 0u);
    EXPECT_GT(s.triangles, 0u);
    EXPECT_LT(s.triangles, 8192u);
    EXPECT_LT(draws.size(), 32u - s.culledChunks) << "neighbouring chunks are drawn in one draw";
    ao().frustumCulling = false;
    const auto all = frame();
    ASSERT_EQ(all.size(), 1u);
    EXPECT_EQ(all[0].indexCount, 8192u * 3);
}

// A model of eight submeshes over four textures, interleaved (0 1 2 3 0 1 2 3); the
// textures are not on disk, so each is the fallback image, a view of its own.
C3DModel interleavedMaterials() {
    C3DModel m;
    const MeshData box = makeBox({1, 1, 1});
    for (int t = 0; t < 4; ++t) {
        m.textures.push_back({"t" + std::to_string(t) + ".png", {}});
        Material mat;
        mat.name = "m" + std::to_string(t);
        mat.textures[int(TextureRole::Diffuse)] = t;
        m.materials.push_back(mat);
    }
    for (int i = 0; i < 8; ++i) {
        Mesh mesh;
        mesh.material = i % 4;
        const auto base = std::uint32_t(m.vertices.size());
        for (Vertex v : box.vertices) {
            v.position += glm::vec3(float(i) * 1.5f - 6.0f, 0, -10);
            m.vertices.push_back(v);
        }
        for (std::uint32_t k : box.indices) mesh.indices.push_back(base + k);
        m.meshes.push_back(mesh);
    }
    return m;
}

TEST_F(Culling, SortingByMaterialIssuesTheSameDrawsWithFewerTextureChanges) {
    rig_->add(interleavedMaterials(), "interleaved");
    rig_->add(interleavedMaterials(), "again");
    ao().drawOrder = DrawOrder::Submitted;
    auto unsorted = frame();
    const DrawStats before = scene().lastDrawStats();
    ao().drawOrder = DrawOrder::Material;
    auto sorted = frame();
    const DrawStats after = scene().lastDrawStats();
    ASSERT_EQ(unsorted.size(), 16u);
    EXPECT_NE(unsorted, sorted) << "the order changed";
    std::sort(unsorted.begin(), unsorted.end());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(unsorted, sorted) << "the same draws, each with its texture and constants";
    EXPECT_EQ(before.textureChanges, 16u);
    EXPECT_EQ(after.textureChanges, 8u);   // two meshes' textures, four each
    EXPECT_EQ(before.triangles, after.triangles);
    // Sorted: each texture's draws are consecutive, one run a texture.
    const auto ordered = frame();
    std::size_t runs = 0;
    std::vector<render::NativeId> seen;
    for (std::size_t i = 0; i < ordered.size(); ++i) {
        if (i > 0 && ordered[i].diffuse == ordered[i - 1].diffuse) continue;
        ++runs;
        EXPECT_EQ(std::count(seen.begin(), seen.end(), ordered[i].diffuse), 0) << "texture met again after another";
        seen.push_back(ordered[i].diffuse);
    }
    EXPECT_EQ(runs, 8u);
}

TEST_F(Culling, NearFirstDrawsTheSameTrianglesNearestFirst) {
    addBox({0, 0, -20});
    addBox({1, 0, -5});
    addBox({-1, 0, -12});
    rig_->add(makePlane(40, 40, 64), {0, -1, 0});   // 32 chunks from z = -20 to 20
    ao().drawOrder = DrawOrder::Submitted;
    auto submitted = frame();
    const DrawStats before = scene().lastDrawStats();
    ao().drawOrder = DrawOrder::FrontToBack;
    auto nearFirst = frame();
    const DrawStats after = scene().lastDrawStats();
    EXPECT_EQ(before.triangles, after.triangles);
    EXPECT_EQ(before.submeshes, after.submeshes);
    // Chunk by chunk now, so more draws; the boxes nearest first.
    EXPECT_GT(after.draws, before.draws);
    std::vector<render::NativeId> boxes;
    for (const auto& d : nearFirst)
        if (d.indexCount == 36) boxes.push_back(d.indexBuffer);
    ASSERT_EQ(boxes.size(), 3u);
    EXPECT_EQ(boxes[0], submitted[1].indexBuffer);   // z = -5
    EXPECT_EQ(boxes[1], submitted[2].indexBuffer);   // z = -12
    EXPECT_EQ(boxes[2], submitted[0].indexBuffer);   // z = -20
    // The same triangles: every index of the floor drawn once either way.
    auto floorIndices = [&](const std::vector<RecordedDraw>& draws) {
        std::vector<std::uint32_t> v;
        for (const auto& d : draws)
            if (d.indexBuffer == submitted.back().indexBuffer)
                for (std::uint32_t i = d.firstIndex; i < d.firstIndex + d.indexCount; ++i) v.push_back(i);
        std::sort(v.begin(), v.end());
        return v;
    };
    const auto a = floorIndices(submitted), b = floorIndices(nearFirst);
    EXPECT_EQ(a, b);
    EXPECT_EQ(std::adjacent_find(a.begin(), a.end()), a.end()) << "no index drawn twice";
}

TEST_F(Culling, AnimatedEntityOutsideIsLeftOutOfItsInstancedDraw) {
    // A small MD2 (its box over every keyframe: 0..6 x 0..4 x 0), twice: once in view,
    // once far right of it. Both share the mesh, so they would be one draw of two instances.
    const C3DModel model = CMd2Model(makeMd2({.numXyz = 5, .numSt = 4, .numTris = 4, .numFrames = 3}), "cull.md2");
    auto mesh = CAnimatedMesh::create(*device_, model, "cull.md2");   // no skin: a warning, the checker
    for (const glm::vec3 at : {glm::vec3(-3, -2, -10), glm::vec3(40, 0, -10)}) {
        CSceneNode& node = scene().root().addChild("md2");
        node.setTranslation(at);
        node.addEntity({.animated = mesh, .animation = mesh->playDefault()});
    }
    auto draws = frame();
    const DrawStats& s = scene().lastAnimatedDrawStats();
    EXPECT_EQ(s.culledSubmeshes, mesh->submeshes().size());
    EXPECT_EQ(s.triangles, mesh->triangleCount());
    ASSERT_EQ(draws.size(), mesh->submeshes().size());
    for (const auto& d : draws) EXPECT_EQ(d.instances, 1u);
    ao().frustumCulling = false;
    draws = frame();
    EXPECT_EQ(scene().lastAnimatedDrawStats().triangles, 2 * mesh->triangleCount());
    for (const auto& d : draws) EXPECT_EQ(d.instances, 2u);
    // Both out of view: nothing drawn at all.
    ao().frustumCulling = true;
    camera().lookAt({0, 0, 0}, {0, 0, 1});
    EXPECT_TRUE(frame().empty());
    EXPECT_EQ(scene().lastAnimatedDrawStats().culledSubmeshes, 2 * mesh->submeshes().size());
}

} // namespace
} // namespace rtgi::test
