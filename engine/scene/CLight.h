#pragma once
// A point light. Lights move by animators (functions of scene time) or by the user; the
// renderer reads their state every frame, so nothing about lighting is precomputed.
#include <functional>
#include <string>

#include <glm/glm.hpp>

namespace rtgi {

struct CLight {
    std::string name;
    glm::vec3 position{0.0f, 5.0f, 0.0f};
    glm::vec3 color{1.0f};
    float intensity = 1.0f;
    float range = 50.0f;   // distance where attenuation reaches zero
    std::function<void(CLight&, double sceneTime)> animator;
};

} // namespace rtgi
