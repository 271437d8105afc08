#pragma once
// Scene-space rays (--method rtao): the ray-traced reference's rays made a real-time
// technique. One pass, shaders/rtao.frag: per pixel AOSettings::samples cosine-weighted rays
// of the AO radius about the surface's geometric normal, from the reference's origins,
// traced as any-hit rays through the scene's BVH (engine/ao/CSceneRays.h: the renderer
// builds it while this method is selected), each pixel on its own low-discrepancy sequence
// that moves on every frame. Denoised and accumulated over frames by default; a still view
// accumulated to a few hundred rays a pixel is the reference (tests/ao/rtao_test.cpp).
// No parameters of its own: rays a pixel (samples), radius and strength are all it reads.
// While the BVH is still building (the first frames after the method is chosen) the
// meshes not yet in it occlude nothing.
#include <cstdint>

#include "ao/AOSettings.h"

namespace rtgi::ao {

// C++ mirror of rtao.frag's RTAOParams block (std140).
struct RTAOConstants {
    float radius = 1.0f;         // ray length, scene units
    float strength = 1.0f;
    // The reference's origin offset (ReferenceAO.h kDefaultOriginOffset, a library this one does
    // not link; tests/ao/rtao_test.cpp holds the two equal).
    float originOffset = 1e-4f;
    int rays = 4;
    std::uint32_t frame = 0;
    int pad[3] = {0, 0, 0};
};
static_assert(sizeof(RTAOConstants) == 32);

// The block for these settings (sanitised) and frame.
RTAOConstants rtaoConstants(const AOSettings& settings, std::uint64_t frameIndex);

} // namespace rtgi::ao
