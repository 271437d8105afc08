#pragma once
// C++ mirrors of the std140 uniform blocks in shaders/include/frame.glsl.
// Every member is a vec4 or mat4, so std140 adds no padding the compiler does not.
#include <cstdint>

#include <glm/glm.hpp>

#include "slots.glsl"   // the slot numbers, shared with the shaders

namespace rtgi {

inline constexpr int kMaxLights = 8;

struct FrameConstants {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 viewProjection{1.0f};
    glm::vec4 cameraPosition{0.0f};
    glm::vec4 ambientColor{1.0f, 1.0f, 1.0f, 0.35f};
    glm::ivec4 lightCount{0};
    glm::vec4 lightPositionRange[kMaxLights]{};
    glm::vec4 lightColor[kMaxLights]{};
    glm::vec4 viewport{0.0f};
    glm::vec4 time{0.0f};
    // The last frame's projection, for motion vectors (the G-buffer's renderer fills it;
    // frameConstants() gives the current one).
    glm::mat4 previousProjection{1.0f};
};
static_assert(sizeof(FrameConstants) == 4 * 64 + 3 * 16 + kMaxLights * 32 + 2 * 16);

struct ObjectConstants {
    glm::mat4 model{1.0f};
    glm::mat4 normalMatrix{1.0f};
    glm::vec4 diffuseOpacity{0.8f, 0.8f, 0.8f, 1.0f};
    glm::vec4 specularShininess{0.0f};
    glm::ivec4 flags{0};
    // Where `model` was the last frame (model-view like `model` in eye-space passes): the
    // G-buffer's motion vectors; equal to `model` when nothing moved or nobody asked.
    glm::mat4 previousModel{1.0f};
};
static_assert(sizeof(ObjectConstants) == 3 * 64 + 3 * 16);

// Uniform-block and texture slots shared by every scene pass (values: slots.glsl).
namespace Slot {
inline constexpr std::uint32_t FrameBlock = RTGI_BLOCK_FRAME;
inline constexpr std::uint32_t ObjectBlock = RTGI_BLOCK_OBJECT;
inline constexpr std::uint32_t DiffuseMap = RTGI_TEX_DIFFUSE;
} // namespace Slot

} // namespace rtgi
