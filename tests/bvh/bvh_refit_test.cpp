// Refit: new positions, the same triangles. The refitted tree must cover what a fresh build
// over the moved vertices covers, and trace the moved mesh as Embree does.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "BvhChecks.h"
#include "bvh/BvhScene.h"
#include "bvh/MeshBvh.h"
#include "core/Error.h"

namespace rtgi::bvh::test {
namespace {

// A sphere of quads (two triangles each), vertices shared between neighbours.
struct Sphere {
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    explicit Sphere(int rings = 40, int segments = 80) {
        for (int r = 0; r <= rings; ++r)
            for (int s = 0; s <= segments; ++s) {
                const float th = 3.1415926f * float(r) / float(rings), ph = 6.2831853f * float(s) / float(segments);
                p.emplace_back(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
            }
        const auto at = [&](int r, int s) { return std::uint32_t(r * (segments + 1) + s); };
        for (int r = 0; r < rings; ++r)
            for (int s = 0; s < segments; ++s)
                idx.insert(idx.end(), {at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s), at(r + 1, s + 1), at(r, s + 1)});
    }
};

// A twist about y, a stretch, and a jitter bigger than a triangle: leaves' triangles fly
// apart, so every box must grow.
std::vector<glm::vec3> deform(const std::vector<glm::vec3>& p, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> j(-0.15f, 0.15f);
    std::vector<glm::vec3> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const float a = 1.5f * p[i].y, c = std::cos(a), s = std::sin(a);
        const glm::vec3 q(c * p[i].x - s * p[i].z, p[i].y * 2.0f, s * p[i].x + c * p[i].z);
        out[i] = q + glm::vec3(j(rng), j(rng), j(rng)) + glm::vec3(3.0f, 0.0f, 0.0f);
    }
    return out;
}

TEST(BvhRefit, CoversWhatAFreshBuildOverTheMovedVerticesCovers) {
    const Sphere mesh;
    MeshBvh tree = MeshBvh::build(mesh.p, mesh.idx, "sphere");
    const std::vector<glm::vec3> moved = deform(mesh.p, 1);
    tree.refit(moved, mesh.idx);
    const std::size_t n = mesh.idx.size() / 3;
    EXPECT_EQ(treeProblem(tree.view(), n), "");
    const MeshBvh fresh = MeshBvh::build(moved, mesh.idx, "sphere.fresh");
    const Box a = rootBox(tree.nodes()), b = rootBox(fresh.nodes());
    EXPECT_EQ(a.min, b.min);
    EXPECT_EQ(a.max, b.max);
    // The same triangles in the same slots, at their new places.
    for (const BvhTriangle& t : tree.triangles()) {
        ASSERT_LT(t.id, n);
        EXPECT_EQ(t.v0, moved[mesh.idx[3 * t.id]]);
        EXPECT_EQ(t.v2, moved[mesh.idx[3 * t.id + 2]]);
    }
}

TEST(BvhRefit, TracesTheMovedMeshAsEmbreeDoes) {
    const Sphere mesh;
    MeshBvh tree = MeshBvh::build(mesh.p, mesh.idx, "sphere");
    for (std::uint32_t step = 1; step <= 3; ++step) {
        const std::vector<glm::vec3> moved = deform(mesh.p, step);
        tree.refit(moved, mesh.idx);
        ASSERT_EQ(treeProblem(tree.view(), mesh.idx.size() / 3), "") << "step " << step;
        const reference::ReferenceScene embree(floats(moved), mesh.idx);
        const Agreement a = compare(tree.view(), embree, randomRays({1.0f, -3.0f, -2.5f}, {5.0f, 3.0f, 2.5f}, 10000, step));
        EXPECT_GT(a.hits, a.rays / 10) << a;
        EXPECT_EQ(a.occludedDiffer, 0u) << a;
        EXPECT_EQ(a.hitMissDiffer, 0u) << a;
        EXPECT_EQ(a.tDiffer, 0u) << a;
    }
}

TEST(BvhRefit, RefusesNaNAndAnotherMeshLeavingTheTreeAsItWas) {
    const Sphere mesh(8, 16);
    MeshBvh tree = MeshBvh::build(mesh.p, mesh.idx, "sphere");
    const std::vector<BvhNode> before = tree.nodes();
    std::vector<glm::vec3> bad = deform(mesh.p, 4);
    bad[5].z = std::nanf("");
    try {
        tree.refit(bad, mesh.idx);
        FAIL() << "a NaN position was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("vertex 5"), std::string::npos) << e.what();
    }
    std::vector<std::uint32_t> fewer(mesh.idx.begin(), mesh.idx.end() - 3);
    EXPECT_THROW(tree.refit(mesh.p, fewer), Error);
    ASSERT_EQ(tree.nodes().size(), before.size());
    for (std::size_t i = 0; i < before.size(); ++i) EXPECT_EQ(tree.nodes()[i].leftMin, before[i].leftMin);
}

TEST(BvhRefit, InsideASceneRefitsOnlyItsOwnMesh) {
    const Sphere mesh(10, 20);
    BvhScene scene;
    const std::uint32_t a = scene.addMesh(MeshBvh::build(mesh.p, mesh.idx, "a"));
    const std::uint32_t b = scene.addMesh(MeshBvh::build(mesh.p, mesh.idx, "b"));
    const std::vector<BvhNode> bBefore(scene.meshView(b).nodes.begin(), scene.meshView(b).nodes.end());
    const std::vector<glm::vec3> moved = deform(mesh.p, 9);
    scene.refitMesh(a, moved, mesh.idx);
    EXPECT_EQ(treeProblem(scene.meshView(a), mesh.idx.size() / 3), "");
    EXPECT_EQ(rootBox(scene.meshView(a).nodes).min, rootBox(MeshBvh::build(moved, mesh.idx).nodes()).min);
    for (std::size_t i = 0; i < bBefore.size(); ++i) EXPECT_EQ(scene.meshView(b).nodes[i].rightMax, bBefore[i].rightMax);
    EXPECT_THROW(scene.refitMesh(7, moved, mesh.idx), Error);
}

} // namespace
} // namespace rtgi::bvh::test
