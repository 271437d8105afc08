// Frustum (scene/Frustum.h): which boxes a camera's frustum culls, perspective and
// orthographic, for boxes beside, across, behind and around the camera, and that a
// rotated, scaled or mirrored item's box is never culled while any point of it is in view.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/CCamera.h"
#include "scene/Frustum.h"

namespace rtgi {
namespace {

Bounds box(const glm::vec3& centre, const glm::vec3& half) {
    Bounds b;
    b.add(centre - half);
    b.add(centre + half);
    return b;
}

// At the origin looking down -Z, 90 degrees vertical field of view, near 1, far 100:
// at depth d the frustum reaches |x|, |y| <= d (aspect 1).
CCamera wideCamera() {
    CCamera c;
    c.setPerspective(glm::radians(90.0f), 1.0f, 100.0f);
    c.lookAt({0, 0, 0}, {0, 0, -1});
    return c;
}

bool culled(const CCamera& camera, const Bounds& b, const glm::mat4& world = glm::mat4(1.0f)) {
    const Frustum f = Frustum::of(camera, 1.0f);
    return Frustum::outside(f.planesFor(world), b);
}

TEST(Frustum, BoxInViewIsKept) {
    EXPECT_FALSE(culled(wideCamera(), box({0, 0, -10}, glm::vec3(1))));
}

TEST(Frustum, BoxWhollyBesideTheViewIsCulled) {
    const CCamera c = wideCamera();
    EXPECT_TRUE(culled(c, box({15, 0, -10}, glm::vec3(1))));    // right of x = 10 at depth 10
    EXPECT_TRUE(culled(c, box({-15, 0, -10}, glm::vec3(1))));
    EXPECT_TRUE(culled(c, box({0, 15, -10}, glm::vec3(1))));
    EXPECT_TRUE(culled(c, box({0, -15, -10}, glm::vec3(1))));
    EXPECT_TRUE(culled(c, box({0, 0, -150}, glm::vec3(1))));    // beyond far
    EXPECT_TRUE(culled(c, box({0, 0, -0.5f}, glm::vec3(0.2f))));   // between the eye and near
}

TEST(Frustum, BoxAcrossTheEdgeIsKept) {
    const CCamera c = wideCamera();
    EXPECT_FALSE(culled(c, box({10.5f, 0, -10}, glm::vec3(1))));   // crosses x = 10
    EXPECT_FALSE(culled(c, box({0, 0, -100.5f}, glm::vec3(1))));   // crosses far
    EXPECT_FALSE(culled(c, box({0, 0, -1}, glm::vec3(0.2f))));      // crosses near
}

TEST(Frustum, BoxBehindTheCameraIsCulled) {
    const CCamera c = wideCamera();
    EXPECT_TRUE(culled(c, box({0, 0, 10}, glm::vec3(1))));
    // Behind and wide: inside the mirror image of the frustum, which w < 0 must not admit.
    EXPECT_TRUE(culled(c, box({0, 0, 20}, glm::vec3(15, 15, 1))));
    // Around the camera (behind and in front at once): kept.
    EXPECT_FALSE(culled(c, box({0, 0, 0}, glm::vec3(5))));
}

TEST(Frustum, FollowsTheCameraPose) {
    CCamera c = wideCamera();
    const Bounds ahead = box({0, 0, -10}, glm::vec3(1));
    c.lookAt({0, 0, 0}, {0, 0, 1});   // turned round
    EXPECT_TRUE(culled(c, ahead));
    c.lookAt({0, 0, -30}, {0, 0, -40});   // walked past it, looking on
    EXPECT_TRUE(culled(c, ahead));
    c.lookAt({0, 0, -30}, {0, 0, 0});     // and back at it
    EXPECT_FALSE(culled(c, ahead));
}

TEST(Frustum, OrthographicCamera) {
    CCamera c;
    c.setOrtho(10.0f, 0.0f, 50.0f);   // |x|, |y| <= 5 at aspect 1, depth 0..50
    c.lookAt({0, 0, 0}, {0, 0, -1});
    EXPECT_FALSE(culled(c, box({3, 0, -10}, glm::vec3(1))));
    EXPECT_FALSE(culled(c, box({5.5f, 0, -10}, glm::vec3(1))));   // crosses x = 5
    EXPECT_TRUE(culled(c, box({7, 0, -10}, glm::vec3(1))));
    EXPECT_TRUE(culled(c, box({0, 7, -40}, glm::vec3(1))));     // no widening with depth
    EXPECT_TRUE(culled(c, box({0, 0, 10}, glm::vec3(1))));      // behind
    EXPECT_TRUE(culled(c, box({0, 0, -60}, glm::vec3(1))));     // beyond far
}

TEST(Frustum, TranslatedAndScaledItems) {
    const CCamera c = wideCamera();
    const Bounds unit = box({0, 0, 0}, glm::vec3(1));
    EXPECT_FALSE(culled(c, unit, glm::translate(glm::mat4(1.0f), {0, 0, -10})));
    EXPECT_TRUE(culled(c, unit, glm::translate(glm::mat4(1.0f), {30, 0, -10})));
    // Stretched along x about x = 18 at depth 10: 8..28 crosses x = 10, 15..21 does not.
    const glm::mat4 at = glm::translate(glm::mat4(1.0f), {18, 0, -10});
    EXPECT_FALSE(culled(c, unit, glm::scale(at, {10, 1, 1})));
    EXPECT_TRUE(culled(c, unit, glm::scale(at, {3, 1, 1})));
    // Mirrored: a box left of the view lands right of it, or inside it.
    const glm::mat4 mirror = glm::scale(glm::mat4(1.0f), {-1, 1, 1});
    EXPECT_TRUE(culled(c, box({-15, 0, -10}, glm::vec3(1)), mirror));
    EXPECT_FALSE(culled(c, box({-5, 0, -10}, glm::vec3(1)), mirror));
    EXPECT_FALSE(culled(c, box({-10.5f, 0, -10}, glm::vec3(1)), mirror));   // lands across x = 10
}

TEST(Frustum, RotatedBoxIsTestedAsItLies) {
    // A thin rod beside the right plane (x + z = 0 at 90 degrees), parallel to it and 1/sqrt(2)
    // outside: every point of it is out of view. A box around it in world space would
    // reach into the view (its corner (7.3, 0, -13.7) is inside), so only a test in the
    // item's own space culls it.
    const CCamera c = wideCamera();
    const Bounds rod = box({0, 0, 0}, {5, 0.2f, 0.2f});
    const glm::mat4 world = glm::rotate(glm::translate(glm::mat4(1.0f), {11, 0, -10}), glm::radians(45.0f), {0, 1, 0});
    EXPECT_TRUE(culled(c, rod, world));
    // Turned across the plane instead, it reaches into the view.
    const glm::mat4 across = glm::rotate(glm::translate(glm::mat4(1.0f), {11, 0, -10}), glm::radians(-45.0f), {0, 1, 0});
    EXPECT_FALSE(culled(c, rod, across));
}

// Whatever the transform (rotation, non-uniform and mirroring scale, translation), a box
// with any point strictly inside the view volume is never culled.
TEST(Frustum, NeverCullsABoxWithAPointInView) {
    std::mt19937 rng(15);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    CCamera c;
    c.setPerspective(glm::radians(60.0f), 0.5f, 60.0f);
    c.lookAt({1, 2, 3}, {4, 1, -20});
    const Frustum f = Frustum::of(c, 1.5f);
    int culledCount = 0, inViewCount = 0;
    for (int trial = 0; trial < 4000; ++trial) {
        const glm::vec3 centre(u(rng) * 5, u(rng) * 5, u(rng) * 5), half(std::abs(u(rng)) * 3 + 0.01f, std::abs(u(rng)) * 3 + 0.01f,
                                                                          std::abs(u(rng)) * 0.5f + 0.01f);
        const Bounds b = box(centre, half);
        glm::mat4 world = glm::translate(glm::mat4(1.0f), {u(rng) * 40, u(rng) * 20, u(rng) * 50 - 20});
        world = glm::rotate(world, u(rng) * 3.14159f, glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(1e-3f)));
        world = glm::scale(world, {u(rng) * 4, u(rng) * 4, u(rng) * 4});
        const bool cull = Frustum::outside(f.planesFor(world), b);
        const glm::dmat4 clip = f.clipFromWorld() * glm::dmat4(world);
        bool anyInside = false;
        for (int k = 0; k < 200 && !anyInside; ++k) {
            // Corners first, then points inside.
            const glm::vec3 t = k < 8 ? glm::vec3(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1) : glm::vec3(u(rng), u(rng), u(rng));
            const glm::dvec4 p = clip * glm::dvec4(glm::dvec3(centre + t * half), 1.0);
            const double m = 1e-3 * std::abs(p.w);
            anyInside = p.w > 0 && std::abs(p.x) < p.w - m && std::abs(p.y) < p.w - m && std::abs(p.z) < p.w - m;
        }
        if (anyInside) {
            ++inViewCount;
            ASSERT_FALSE(cull) << "trial " << trial << ": a box with a point in view was culled";
        }
        culledCount += cull;
    }
    // Both sides of the test were exercised.
    EXPECT_GT(culledCount, 500);
    EXPECT_GT(inViewCount, 100);
}

TEST(Frustum, EmptyOrNonFiniteBoxesAreKept) {
    const CCamera c = wideCamera();
    EXPECT_FALSE(culled(c, Bounds{}));
    Bounds nan;
    nan.min = glm::vec3(std::nanf(""));
    nan.max = glm::vec3(std::nanf(""));
    EXPECT_FALSE(culled(c, nan));
    EXPECT_FALSE(culled(c, box({15, 0, -10}, glm::vec3(1)), glm::mat4(std::nanf(""))));
}

} // namespace
} // namespace rtgi
