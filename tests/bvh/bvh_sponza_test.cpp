// Sponza (66,450 triangles) through the engine's OBJ loader: the tree's invariants and
// bytes, and the walk of the GPU layout against Embree on 10^5 random rays.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>

#include "BvhChecks.h"
#include "TestData.h"
#include "bvh/BvhScene.h"
#include "bvh/MeshBvh.h"
#include "model/ModelFactory.h"

namespace rtgi::bvh::test {
namespace {

struct Sponza {
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    glm::vec3 lo{0.0f}, hi{0.0f};
};

Sponza loadSponza(const std::filesystem::path& path) {
    const RenderArrays a = loadModel(path).renderArrays();
    Sponza s;
    s.p.reserve(a.vertices.size());
    for (const Vertex& v : a.vertices) s.p.push_back(v.position);
    s.idx = a.indices;
    s.lo = glm::vec3(INFINITY), s.hi = glm::vec3(-INFINITY);
    for (std::uint32_t i : s.idx) s.lo = glm::min(s.lo, s.p[i]), s.hi = glm::max(s.hi, s.p[i]);
    return s;
}

TEST(BvhSponza, TreeHoldsEveryTriangleOnceInAtMost64BytesATriangle) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    const Sponza s = loadSponza(path);
    const auto t0 = std::chrono::steady_clock::now();
    const MeshBvh tree = MeshBvh::build(s.p, s.idx, "sponza.obj");
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(treeProblem(tree.view(), s.idx.size() / 3), "");
    EXPECT_EQ(rootBox(tree.nodes()).min, s.lo);
    EXPECT_EQ(rootBox(tree.nodes()).max, s.hi);
    std::cout << "[ bvh      ] sponza: " << tree.triangleCount() << " triangles, " << tree.nodes().size() << " nodes, depth "
              << tree.depth() << ", " << tree.bytes() << " bytes = " << tree.bytesPerTriangle() << " bytes a triangle, built in "
              << ms << " ms\n";
    EXPECT_LE(tree.bytesPerTriangle(), 64.0);
}

// Embree (robust mode) and our walk are both watertight, so hit or miss must match on every
// ray. The nearest t must match too; where the triangle differs, both lie at that t (a ray
// through an edge or vertex two triangles share), which a one-triangle Embree scene confirms.
TEST(BvhSponza, WalkOfTheGpuLayoutAgreesWithEmbreeOn100000RandomRays) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    const Sponza s = loadSponza(path);
    const MeshBvh tree = MeshBvh::build(s.p, s.idx, "sponza.obj");
    const reference::ReferenceScene embree(floats(s.p), s.idx);
    const glm::vec3 margin = (s.hi - s.lo) * 0.05f;
    const std::vector<Ray> rays = randomRays(s.lo + margin, s.hi - margin, 100000, 2024);
    auto tieAt = [&](const BvhHit& h, const Ray& r) -> std::optional<float> {
        const std::vector<glm::vec3> one = {s.p[s.idx[3 * h.triangle]], s.p[s.idx[3 * h.triangle + 1]], s.p[s.idx[3 * h.triangle + 2]]};
        const std::vector<std::uint32_t> i012 = {0, 1, 2};
        const auto e = reference::ReferenceScene(floats(one), i012).intersect(r.origin, r.dir, r.tnear, r.tfar);
        return e ? std::optional<float>(e->t) : std::nullopt;
    };
    const Agreement a = compare(tree.view(), embree, rays, tieAt);
    std::cout << "[ bvh      ] sponza: " << a << "\n";
    EXPECT_GT(a.hits, a.rays / 2) << a;
    EXPECT_EQ(a.occludedDiffer, 0u) << a;
    EXPECT_EQ(a.hitMissDiffer, 0u) << a;
    EXPECT_EQ(a.tDiffer, 0u) << a;
    EXPECT_LE(a.idTies, a.rays / 1000) << a;
}

} // namespace
} // namespace rtgi::bvh::test
