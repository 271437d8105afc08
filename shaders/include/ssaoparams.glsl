// SSAO's own constants (std140). Needs include/aoparams.glsl first.
// C++ mirror: SSAOConstants in engine/ao/techniques/SSAOTechnique.h.
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_SSAO_PARAMS) uniform SSAOParams {
    float radius;                 // scene units
    float falloff;                // k
    float strength;
    float bias;                   // in radii
    int samples;
    int noiseOffset;              // texel offset into the noise tile, x + 4 * y
    int depthLevels;              // levels of the depth MIP chain (1: none; DEPTH_MIP only)
    vec4 kernel[256];             // sample offsets in the unit ball (xyz), w = their length
} ssao;
