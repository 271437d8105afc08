#pragma once
// Private to rtgi_reference: the Embree objects behind ReferenceScene, and the one
// operation the integrator needs from them (a 16-ray occlusion packet).
#include <embree3/rtcore.h>

#include <cstdint>

#include "reference/ReferenceScene.h"

namespace rtgi::reference {

struct ReferenceScene::Impl {
    RTCDevice device = nullptr;
    RTCScene scene = nullptr;
    std::size_t triangles = 0, vertices = 0;
    glm::vec3 lo{0.0f}, hi{0.0f};
    Hash128 hash;

    ~Impl();

    // Rays [0, count) of the packet (count <= 16) share one origin and tnear/tfar;
    // returns a bit mask of the occluded ones.
    std::uint32_t occluded16(glm::vec3 origin, const glm::vec3* dirs, int count, float tnear,
                             float tfar) const;
};

} // namespace rtgi::reference
