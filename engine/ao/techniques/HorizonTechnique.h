#pragma once
// Horizon-based AO in screen-space slices: GTAO (variant 0, Jimenez et al. 2016) and
// visibility-bitmask AO (variant 1, Therrien, Levesque & Gilet 2023) share this module, its
// slice walk (shaders/horizon.frag) and a depth MIP chain (ao/DepthMipChain.h) so large
// radii read few texels. AOSettings::samples is the budget of depth samples per pixel:
// `slices` directions, each walked max(1, samples / (2 slices)) steps on both sides.
// Parameters: slices, falloffRange and thinOccluder (GTAO), thickness (bitmask, in radii),
// radiusMultiplier, finalPower.
#include <cstdint>

#include "ao/AOSettings.h"

namespace rtgi::ao {

// C++ mirror of horizon.frag's HorizonParams block (std140).
struct HorizonConstants {
    float radius = 1.0f;         // scene units, the radius multiplier applied
    float strength = 1.0f;
    float falloffRange = 0.0f;   // GTAO: fraction of the radius
    float thinOccluder = 0.0f;   // GTAO
    float thickness = 0.0f;      // bitmask: in radii
    float finalPower = 1.0f;
    int slices = 2;
    int steps = 4;               // per side
    int mode = 0;                // 0 GTAO, 1 bitmask
    int depthLevels = 1;
    std::uint32_t frame = 0;
    int pad = 0;
};
static_assert(sizeof(HorizonConstants) == 48);

// The block for these settings (sanitised), variant and frame.
HorizonConstants horizonConstants(const AOSettings& settings, int variant, std::uint64_t frameIndex, int depthLevels);

} // namespace rtgi::ao
