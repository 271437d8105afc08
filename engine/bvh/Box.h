#pragma once
// An axis-aligned box, min and max corners inclusive; min > max on some axis is empty.
#include <glm/glm.hpp>

namespace rtgi::bvh {

struct Box {
    glm::vec3 min{0.0f}, max{0.0f};
};

} // namespace rtgi::bvh
