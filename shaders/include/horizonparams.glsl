// The horizon techniques' constants (std140): GTAO and visibility-bitmask AO, horizon.frag.
// C++ mirror: HorizonConstants in engine/ao/techniques/HorizonTechnique.h.
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_HORIZON_PARAMS) uniform HorizonParams {
    float radius;                 // scene units, the radius multiplier applied
    float strength;
    float falloffRange;           // GTAO: fraction of the radius over which an occluder fades out
    float thinOccluder;           // GTAO: how far the horizon falls back towards lower samples, 0..1
    float thickness;              // bitmask: occluder thickness, scene units
    float finalPower;             // visibility ^ finalPower
    int slices;
    int steps;                    // per side of a slice
    int mode;                     // 0 GTAO, 1 visibility bitmask
    int depthLevels;              // levels of the depth MIP chain bound (1 .. 5)
    uint frame;                   // rotates the slices and steps from frame to frame
    int pad;
} horizon;
