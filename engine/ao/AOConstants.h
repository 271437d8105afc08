#pragma once
// C++ mirrors of the uniform blocks every AO pass shares: shaders/include/aoparams.glsl's
// AOView, blur.frag's Blur and composite.frag's Composite. A technique's own block (its
// parameters) is declared in its module (techniques/).
#include <cstdint>

#include <glm/glm.hpp>

#include "scene/SceneConstants.h"

namespace rtgi::ao {

// Uniform slots of the AO passes, after the scene's (values: slots.glsl, through SceneConstants.h).
inline constexpr std::uint32_t kViewBlock = RTGI_BLOCK_AO_VIEW;         // AOView
inline constexpr std::uint32_t kCompositeBlock = RTGI_BLOCK_COMPOSITE;  // Composite
inline constexpr std::uint32_t kPassBlock = RTGI_BLOCK_AO_PASS;         // the pass's own block: a technique's, Blur

struct AOViewConstants {
    glm::mat4 projection{1.0f};
    glm::vec4 projectionScale{1.0f};   // x = P[0][0], y = P[1][1], z = 1 for ortho
    glm::vec4 gbufferSize{0.0f};       // w, h, 1/w, 1/h
    glm::vec4 targetSize{0.0f};        // of the pass's target
};
static_assert(sizeof(AOViewConstants) == 64 + 3 * 16);

struct BlurConstants {
    glm::vec4 direction{0.0f};   // xy = texel step, z = depth sharpness
};

struct CompositeConstants {
    glm::vec4 lightPositionRange[kMaxLights]{};
    glm::vec4 lightColor[kMaxLights]{};
    glm::ivec4 lightCount{0};
    glm::vec4 ambient{1.0f};
    glm::ivec4 flags{0};
    glm::vec4 background{0.0f};
};

} // namespace rtgi::ao
