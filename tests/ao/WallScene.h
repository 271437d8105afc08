#pragma once
// The floor-near-a-wall scene of the accuracy tests (wall_profile_test, bent_normals_test):
// floor y = 0 (z from 0 towards the camera), wall z = 0 facing +z, 4 R tall, 40 R wide,
// seen 45 degrees down so that the wall is visible up to 1.3 R above the floor. For rays
// of length R the wall is infinite: a ray from the floor climbs at most R.
#include "AOTestCases.h"

namespace rtgi::test {

inline void wallScene(COffscreenRenderer& rig, float radius) {
    rig.resetScene();
    rig.add(makePlane(40 * radius, 40 * radius, 4), {0, 0, 20 * radius});
    rig.add(makePlane(40 * radius, 4 * radius, 4), {0, 2 * radius, 0}, rotationX(90.0f));
    rig.camera().setPerspective(glm::radians(60.0f), 0.05f * radius, 100.0f * radius);
    rig.camera().lookAt(glm::vec3(0, 2.0f, 2.6f) * radius, glm::vec3(0, 0, 0.6f) * radius);
}

} // namespace rtgi::test
