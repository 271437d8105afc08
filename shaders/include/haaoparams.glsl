// HAAO's own constants (std140), read by haao.frag and downsample.frag.
// C++ mirror: HAAOConstants in engine/ao/techniques/HAAOTechnique.h.
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_HAAO_PARAMS) uniform HAAOParams {
    float radius;                 // r_far, scene units
    float strength;
    float epsilon;                // far: smallest occlusion that counts
    float coarseFactor;           // far: block size of the coarse buffer
    float maxFarPixels;           // far: gather window cap, in coarse pixels
    int samples;
    int neighbourhood;            // near: 0 square, 1 random
    int mode;                     // 0 near, 1 far, 2 both
} haao;
