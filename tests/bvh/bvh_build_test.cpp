// Building a mesh's tree: the layout's invariants, and input that is empty, degenerate,
// huge or not finite.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <thread>

#include "BvhChecks.h"
#include "bvh/MeshBvh.h"
#include "bvh/TreeBuilder.h"
#include "core/Error.h"

namespace rtgi::bvh::test {
namespace {

struct Soup {
    std::vector<glm::vec3> p;
    std::vector<std::uint32_t> idx;
    void triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c) {
        const auto base = std::uint32_t(p.size());
        p.insert(p.end(), {a, b, c});
        idx.insert(idx.end(), {base, base + 1, base + 2});
    }
};

// n small triangles scattered in a unit cube.
Soup scattered(int n, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f), e(-0.05f, 0.05f);
    Soup s;
    for (int i = 0; i < n; ++i) {
        const glm::vec3 c(u(rng), u(rng), u(rng));
        s.triangle(c + glm::vec3(e(rng), e(rng), e(rng)), c + glm::vec3(e(rng), e(rng), e(rng)), c + glm::vec3(e(rng), e(rng), e(rng)));
    }
    return s;
}

TEST(BvhBuild, EveryTriangleInExactlyOneLeafAndEveryBoxHoldsItsChildren) {
    for (int n : {1, 2, 3, 7, 8, 9, 100, 5000}) {
        const Soup s = scattered(n, std::uint32_t(n));
        const MeshBvh tree = MeshBvh::build(s.p, s.idx, "soup");
        EXPECT_EQ(treeProblem(tree.view(), std::size_t(n)), "") << n << " triangles";
        EXPECT_EQ(tree.triangleCount(), std::size_t(n));
        EXPECT_LE(tree.depth(), kMaxDepth);
    }
}

// Both builders over bare boxes (the top level's input): every box in one leaf, inside it.
TEST(BvhBuild, BothTreeBuildersHoldEveryBoxOnce) {
    std::mt19937 rng(4);
    std::uniform_real_distribution<float> u(-10.0f, 10.0f);
    for (std::size_t n : {0u, 1u, 2u, 3u, 5u, 64u, 1000u}) {
        std::vector<Box> boxes(n);
        for (Box& b : boxes) {
            const glm::vec3 a(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
            b = {glm::min(a, c), glm::max(a, c)};
        }
        for (bool embree : {false, true}) {
            const BuiltTree t = embree ? buildTree(boxes, {.maxLeafSize = 1}, "boxes") : buildMedianTree(boxes);
            ASSERT_EQ(t.order.size(), n);
            const std::string problem = shapeProblem(t.nodes, n, n, [&](std::uint32_t slot, glm::vec3 lo, glm::vec3 hi, std::uint32_t& id) {
                id = t.order[slot];
                return holds(lo, hi, boxes[id].min) && holds(lo, hi, boxes[id].max) ? std::string() : "box " + std::to_string(id) + " sticks out";
            });
            EXPECT_EQ(problem, "") << n << " boxes, " << (embree ? "rtcBuildBVH" : "median split");
        }
    }
}

TEST(BvhBuild, AgreesWithEmbreeOnRandomRays) {
    const Soup s = scattered(3000, 7);
    const MeshBvh tree = MeshBvh::build(s.p, s.idx, "soup");
    const reference::ReferenceScene embree(floats(s.p), s.idx);
    const Agreement a = compare(tree.view(), embree, randomRays(glm::vec3(-0.2f), glm::vec3(1.2f), 20000, 3));
    EXPECT_GT(a.hits, a.rays / 5) << a;
    EXPECT_EQ(a.occludedDiffer, 0u) << a;
    EXPECT_EQ(a.hitMissDiffer, 0u) << a;
    EXPECT_EQ(a.tDiffer, 0u) << a;
}

// Loaders build their meshes' trees on their own threads, at once, on Embree's one device.
TEST(BvhBuild, ConcurrentBuildsGiveTheSameTreeAsOneAlone) {
    const Soup s = scattered(20000, 8);
    const MeshBvh alone = MeshBvh::build(s.p, s.idx, "soup");
    std::vector<MeshBvh> trees(4);
    {
        std::vector<std::jthread> threads;
        for (MeshBvh& t : trees) threads.emplace_back([&] { t = MeshBvh::build(s.p, s.idx, "soup"); });
    }
    for (const MeshBvh& t : trees) {
        ASSERT_EQ(t.nodes().size(), alone.nodes().size());
        EXPECT_EQ(std::memcmp(t.nodes().data(), alone.nodes().data(), alone.nodes().size() * sizeof(BvhNode)), 0);
        EXPECT_EQ(std::memcmp(t.triangles().data(), alone.triangles().data(), alone.triangles().size() * sizeof(BvhTriangle)), 0);
    }
}

TEST(BvhBuild, AnEmptyMeshIsAValidTreeThatNothingHits) {
    const MeshBvh tree = MeshBvh::build({}, {}, "empty");
    EXPECT_EQ(treeProblem(tree.view(), 0), "");
    EXPECT_EQ(tree.nodes().size(), 1u);
    EXPECT_FALSE(occluded(tree.view(), glm::vec3(0.0f), glm::vec3(1, 0, 0), 0.0f, INFINITY));
    EXPECT_FALSE(intersect(tree.view(), glm::vec3(-1.0f), glm::vec3(1, 1, 1), 0.0f, INFINITY));
}

TEST(BvhBuild, ANonFinitePositionIsRefusedNamingTheVertex) {
    Soup s = scattered(10, 1);
    s.p[7].y = std::numeric_limits<float>::quiet_NaN();
    try {
        (void)MeshBvh::build(s.p, s.idx, "bad.obj");
        FAIL() << "a NaN position was accepted";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad.obj"), std::string::npos) << what;
        EXPECT_NE(what.find("vertex 7"), std::string::npos) << what;
        EXPECT_NE(what.find("non-finite"), std::string::npos) << what;
    }
    s.p[7].y = INFINITY;
    EXPECT_THROW((void)MeshBvh::build(s.p, s.idx, "bad.obj"), Error);
}

TEST(BvhBuild, BadIndicesAreRefused) {
    Soup s = scattered(4, 2);
    s.idx[5] = 99;
    EXPECT_THROW((void)MeshBvh::build(s.p, s.idx, "m"), Error);
    s.idx.pop_back();
    EXPECT_THROW((void)MeshBvh::build(s.p, s.idx, "m"), Error);
}

TEST(BvhBuild, DegenerateTrianglesAreKeptAndNeverHit) {
    Soup s;
    s.triangle({0, 0, 0}, {0, 0, 0}, {0, 0, 0});          // a point
    s.triangle({0, 0, 0}, {1, 0, 0}, {2, 0, 0});          // a line
    s.triangle({0, -1, 0}, {0, 1, 0}, {0, 1, 0});         // two vertices the same
    const MeshBvh tree = MeshBvh::build(s.p, s.idx, "degenerate");
    EXPECT_EQ(treeProblem(tree.view(), 3), "");
    for (glm::vec3 d : {glm::vec3(0, 0, 1), glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::vec3(1, 1, 1)}) {
        EXPECT_FALSE(occluded(tree.view(), -d, d, 0.0f, INFINITY));
        EXPECT_FALSE(intersect(tree.view(), glm::vec3(0.5f, 0.0f, -1.0f), d, 0.0f, INFINITY));
    }
}

TEST(BvhBuild, HugeAndTinyTrianglesTraceWithoutNaN) {
    Soup s;
    const float big = 1e18f;
    s.triangle({-big, -big, 0}, {big, -big, 0}, {0, big, 0});    // a floor a light year across
    s.triangle({0, 0, 5}, {1e-6f, 0, 5}, {0, 1e-6f, 5});          // a speck above it
    const MeshBvh tree = MeshBvh::build(s.p, s.idx, "extremes");
    EXPECT_EQ(treeProblem(tree.view(), 2), "");
    const reference::ReferenceScene embree(floats(s.p), s.idx);
    std::size_t hits = 0;
    for (const Ray& r : randomRays(glm::vec3(-10.0f), glm::vec3(10.0f), 2000, 5)) {
        const auto h = intersect(tree.view(), r.origin, r.dir, r.tnear, r.tfar);
        if (h) {
            ++hits;
            EXPECT_TRUE(std::isfinite(h->t));
        }
        EXPECT_EQ(occluded(tree.view(), r.origin, r.dir, r.tnear, r.tfar), embree.occluded(r.origin, r.dir, r.tnear, r.tfar));
    }
    EXPECT_GT(hits, 100u);
    // Straight down onto the speck, then past it onto the floor.
    const auto speck = intersect(tree.view(), {2e-7f, 2e-7f, 10}, {0, 0, -1}, 0.0f, INFINITY);
    ASSERT_TRUE(speck);
    EXPECT_EQ(speck->triangle, 1u);
    EXPECT_FLOAT_EQ(speck->t, 5.0f);
    const auto floor = intersect(tree.view(), {3, 3, 10}, {0, 0, -2}, 0.0f, INFINITY);
    ASSERT_TRUE(floor);
    EXPECT_EQ(floor->triangle, 0u);
    EXPECT_FLOAT_EQ(floor->t, 5.0f);
}

TEST(BvhBuild, RaysThatAreZeroOrNaNHitNothingAndAxisRaysHitFlatBoxes) {
    Soup s;
    s.triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});   // flat in z: its leaf's box has no depth
    const MeshBvh tree = MeshBvh::build(s.p, s.idx, "flat");
    EXPECT_FALSE(occluded(tree.view(), {0.2f, 0.2f, 1}, {0, 0, 0}, 0.0f, INFINITY));
    const float nan = std::numeric_limits<float>::quiet_NaN();
    EXPECT_FALSE(occluded(tree.view(), {nan, 0.2f, 1}, {0, 0, -1}, 0.0f, INFINITY));
    EXPECT_FALSE(intersect(tree.view(), {0.2f, 0.2f, 1}, {0, nan, -1}, 0.0f, INFINITY));
    EXPECT_FALSE(occluded(tree.view(), {0.2f, 0.2f, 1}, {0, 0, -1}, 0.0f, nan));
    // Exactly along an axis (two direction components zero) onto the flat box.
    const auto h = intersect(tree.view(), {0.25f, 0.25f, 1}, {0, 0, -1}, 0.0f, INFINITY);
    ASSERT_TRUE(h);
    EXPECT_FLOAT_EQ(h->t, 1.0f);
    // Both sides, and the segment's ends count.
    EXPECT_TRUE(occluded(tree.view(), {0.25f, 0.25f, -1}, {0, 0, 1}, 0.0f, INFINITY));
    EXPECT_TRUE(occluded(tree.view(), {0.25f, 0.25f, -1}, {0, 0, 1}, 0.0f, 1.0f));
    EXPECT_FALSE(occluded(tree.view(), {0.25f, 0.25f, -1}, {0, 0, 1}, 0.0f, 0.999f));
    EXPECT_FALSE(occluded(tree.view(), {0.25f, 0.25f, -1}, {0, 0, 1}, 1.001f, 5.0f));
}

} // namespace
} // namespace rtgi::bvh::test
