// ReferenceScene::intersect: nearest hit, its distance, triangle id and geometric normal.
#include <gtest/gtest.h>

#include "TestScenes.h"

namespace rtgi::reference::test {
namespace {

TEST(ReferenceIntersect, NearestHitDistanceTriangleAndWindingNormal) {
    Mesh m;
    m.floor(1.0f);                                               // z = 0, triangles 0, 1 (CCW seen from +z)
    m.quad({-1, -1, -2}, {1, -1, -2}, {1, 1, -2}, {-1, 1, -2});  // z = -2, triangles 2, 3
    const ReferenceScene s = m.build();
    const auto hit = s.intersect({0.25f, -0.5f, 3.0f}, {0, 0, -1}, 0.0f, 100.0f);
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->t, 3.0f, 1e-5f);
    EXPECT_LT(hit->triangle, 2u);
    // (v1-v0) x (v2-v0) of a counter-clockwise quad seen from +z points to +z.
    EXPECT_NEAR(hit->normal.z, 1.0f, 1e-6f);
    EXPECT_NEAR(hit->normal.x, 0.0f, 1e-6f);
    // From below, the same triangle is hit (double-sided) with the same normal.
    const auto below = s.intersect({0.25f, -0.5f, -1.0f}, {0, 0, 2}, 0.0f, 100.0f);
    ASSERT_TRUE(below.has_value());
    EXPECT_NEAR(below->t, 0.5f, 1e-5f);   // t in units of |dir|
    EXPECT_NEAR(below->normal.z, 1.0f, 1e-6f);
    // tnear past the first plane finds the second one.
    const auto second = s.intersect({0.25f, -0.5f, 3.0f}, {0, 0, -1}, 3.5f, 100.0f);
    ASSERT_TRUE(second.has_value());
    EXPECT_NEAR(second->t, 5.0f, 1e-5f);
    EXPECT_GE(second->triangle, 2u);
}

TEST(ReferenceIntersect, MissesOutsideAndBeyondTfar) {
    Mesh m;
    m.floor(1.0f);
    const ReferenceScene s = m.build();
    EXPECT_FALSE(s.intersect({2.0f, 0.0f, 1.0f}, {0, 0, -1}, 0.0f, 100.0f).has_value());
    EXPECT_FALSE(s.intersect({0.0f, 0.0f, 1.0f}, {0, 0, -1}, 0.0f, 0.5f).has_value());
    EXPECT_FALSE(s.intersect({0.0f, 0.0f, 1.0f}, {0, 0, 1}, 0.0f, 100.0f).has_value());
    const ReferenceScene empty(std::span<const float>{}, std::span<const std::uint32_t>{});
    EXPECT_FALSE(empty.intersect({0, 0, 1}, {0, 0, -1}, 0.0f, 100.0f).has_value());
}

TEST(ReferenceIntersect, TiltedTriangleNormalIsUnitAndCrossProduct) {
    const std::vector<float> xyz = {0, 0, 0, 2, 0, 1, 0, 2, 0};
    const std::vector<std::uint32_t> idx = {0, 1, 2};
    const ReferenceScene s(xyz, idx);
    const auto hit = s.intersect({0.3f, 0.3f, 5.0f}, {0, 0, -1}, 0.0f, 100.0f);
    ASSERT_TRUE(hit.has_value());
    const glm::vec3 expected = glm::normalize(glm::cross(glm::vec3(2, 0, 1), glm::vec3(0, 2, 0)));
    EXPECT_NEAR(glm::length(hit->normal), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::dot(hit->normal, expected), 1.0f, 1e-6f);
    EXPECT_EQ(hit->triangle, 0u);
}

} // namespace
} // namespace rtgi::reference::test
