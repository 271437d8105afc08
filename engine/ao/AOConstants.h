#pragma once
// C++ mirrors of shaders/include/aoparams.glsl's AOParams and composite.frag's Composite.
#include <glm/glm.hpp>

#include "scene/SceneConstants.h"

namespace rtgi::ao {

// The uniform-block slot of AOParams (aoparams.glsl): a pass of its own that reads the
// same parameters as the AO passes (a benchmark's fetch-bound reference) binds it here.
inline constexpr std::uint32_t kAOParamsSlot = 2;

struct AOConstants {
    glm::mat4 projection{1.0f};
    glm::vec4 projectionScale{1.0f};
    glm::vec4 gbufferSize{0.0f};
    glm::vec4 targetSize{0.0f};
    glm::vec4 params0{0.0f};
    glm::vec4 params1{0.0f};
    glm::ivec4 iparams{0};
    glm::vec4 blurDirection{0.0f};
    glm::vec4 kernel[256]{};
};
static_assert(sizeof(AOConstants) == 64 + 7 * 16 + 256 * 16);

struct CompositeConstants {
    glm::vec4 lightPositionRange[kMaxLights]{};
    glm::vec4 lightColor[kMaxLights]{};
    glm::ivec4 lightCount{0};
    glm::vec4 ambient{1.0f};
    glm::ivec4 flags{0};
    glm::vec4 background{0.0f};
};

} // namespace rtgi::ao
