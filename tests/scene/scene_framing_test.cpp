// The rules that frame a scene from its bounds (scene/SceneFraming.h): the numbers the
// demo, the benchmarks and rtgi-tradeoff set their radius and planes from.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/SceneFraming.h"

namespace rtgi {
namespace {

Bounds box(glm::vec3 min, glm::vec3 max) {
    Bounds b;
    b.add(min);
    b.add(max);
    return b;
}

TEST(SceneFraming, RadiusAndPlanesFollowTheBounds) {
    const SceneFraming f = frameScene(box({-1, 0, -2}, {3, 2, 2}));   // 4 x 2 x 4
    EXPECT_EQ(f.size, glm::vec3(4, 2, 4));
    EXPECT_EQ(f.centre, glm::vec3(1, 1, 0));
    EXPECT_FLOAT_EQ(f.extent, 4.0f);
    EXPECT_FLOAT_EQ(f.diagonal, 6.0f);
    EXPECT_FLOAT_EQ(f.aoRadius, 0.03f * 6.0f);
    EXPECT_FLOAT_EQ(f.nearPlane, 4e-3f);
    EXPECT_FLOAT_EQ(f.farPlane, 40.0f);
}

TEST(SceneFraming, AFlatOrEmptyBoxStillHasPositivePlanes) {
    const SceneFraming point = frameScene(box({1, 1, 1}, {1, 1, 1}));
    EXPECT_GT(point.nearPlane, 0.0f);
    EXPECT_GT(point.farPlane, point.nearPlane);
}

TEST(SceneFraming, ZUpTurnsUprightAndTheTurnedBoundsAreExact) {
    EXPECT_TRUE(isZUpFormat(ModelFormat::ThreeDS));
    EXPECT_TRUE(isZUpFormat(ModelFormat::Md2));
    EXPECT_FALSE(isZUpFormat(ModelFormat::Obj));
    EXPECT_FALSE(isZUpFormat(std::nullopt)) << "a model built in code is Y-up";
    // +Z (up in the file) becomes +Y (up for the camera); +Y goes to -Z.
    const glm::vec3 up = zUpToYUp() * glm::vec3(0, 0, 1), ahead = zUpToYUp() * glm::vec3(0, 1, 0);
    EXPECT_NEAR(up.y, 1.0f, 1e-6f);
    EXPECT_NEAR(ahead.z, -1.0f, 1e-6f);
    const Bounds z = box({-1, -2, 0}, {1, 3, 10});
    const Bounds y = turnZUpToYUp(z);
    EXPECT_EQ(y.min, glm::vec3(-1, 0, -3));
    EXPECT_EQ(y.max, glm::vec3(1, 10, 2));
    // The same box as the rotation's corners give, to rounding.
    const Bounds r = transformBounds(z, glm::mat4_cast(zUpToYUp()));
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(r.min[i], y.min[i], 1e-5f);
        EXPECT_NEAR(r.max[i], y.max[i], 1e-5f);
    }
}

TEST(SceneFraming, TransformedBoundsHoldEveryMovedCorner) {
    const Bounds b = transformBounds(box({0, 0, 0}, {1, 1, 1}), glm::translate(glm::mat4(1), {5, 0, -2}));
    EXPECT_EQ(b.min, glm::vec3(5, 0, -2));
    EXPECT_EQ(b.max, glm::vec3(6, 1, -1));
}

} // namespace
} // namespace rtgi
