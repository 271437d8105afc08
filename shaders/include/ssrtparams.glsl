// Screen-space rays' constants (std140), ssrt.frag and hybrid.frag. Needs include/aoparams.glsl first.
// C++ mirror: SSRTConstants in engine/ao/techniques/SSRTTechnique.h.
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_SSRT_PARAMS) uniform SSRTParams {
    float radius;                 // ray length, scene units
    float strength;
    float thickness;              // of every depth sample as an occluder, scene units
    float originOffset;           // the reference's: origins P + offset * max(1, |P|inf) * N
    int rays;                     // per pixel and frame
    int maxSteps;                 // depth samples a ray at most
    uint frame;                   // index of this frame's rays in each pixel's sequence
    int depthLevels;              // of the hierarchical march's bound; 0: every sample tested
} ssrt;
