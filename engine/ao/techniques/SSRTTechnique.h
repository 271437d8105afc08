#pragma once
// Screen-space rays (--method ssrt): the screen-space limit (reference/ScreenSpaceLimit.h)
// made a real-time technique. One pass, shaders/ssrt.frag: per pixel AOSettings::samples
// cosine-weighted rays of the AO radius, marched through the depth buffer as a height field
// of thickness `rayThickness` (in radii), the limit's depth bias and tangent-plane surfaces,
// each pixel on its own low-discrepancy sequence that moves on every frame. Denoised and
// accumulated over frames by default, so a still view converges to the limit's image at the
// same thickness. Parameters: rayThickness (fitted), maxSteps (depth samples a ray at
// most; a ray crossing more pixels spaces its samples out and jitters them) and
// hierarchicalDepth (on by default: the march skips open space by a bound of the nearest
// surfaces, ao/NearestSurfaceChain.h, with the same answer as testing every sample).
#include <cstdint>
#include <string_view>

#include "ao/AOSettings.h"

namespace rtgi::ao {

// C++ mirror of the SSRTParams block (std140) of ssrt.frag and hybrid.frag.
struct SSRTConstants {
    float radius = 1.0f;         // ray length, scene units
    float strength = 1.0f;
    float thickness = 1.0f;      // scene units
    // The reference's origin offset (ReferenceAO.h kDefaultOriginOffset, a library this one does
    // not link; tests/ao/ssrt_test.cpp holds the two equal).
    float originOffset = 1e-4f;
    int rays = 4;
    int maxSteps = 64;
    std::uint32_t frame = 0;
    int depthLevels = 0;         // of the hierarchical march's bound (NearestSurfaceChain.h); 0: none
};
static_assert(sizeof(SSRTConstants) == 32);

// The block for these settings (sanitised) and frame.
SSRTConstants ssrtConstants(const AOSettings& settings, std::uint64_t frameIndex);
// The same block for a method that marches rays on screen with a thickness (in radii) and a
// step count of its own parameters (the hybrid's, HybridTechnique.h).
SSRTConstants marchConstants(const AOSettings& settings, std::uint64_t frameIndex, std::string_view thicknessKey,
                             std::string_view stepsKey);

} // namespace rtgi::ao
