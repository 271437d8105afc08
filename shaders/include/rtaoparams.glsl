// Scene-space rays' constants (std140), rtao.frag. Needs include/aoparams.glsl first.
// C++ mirror: RTAOConstants in engine/ao/techniques/RTAOTechnique.h.
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_RTAO_PARAMS) uniform RTAOParams {
    float radius;                 // ray length, scene units
    float strength;
    float originOffset;           // the reference's: origins P + offset * max(1, |P|inf) * N
    int rays;                     // per pixel and frame
    uint frame;                   // index of this frame's rays in each pixel's sequence
    int pad0, pad1, pad2;
} rtao;
