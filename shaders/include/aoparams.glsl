// Constants of the AO passes (std140; C++ mirror: AOConstants in engine/ao/AOConstants.h).
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_AO_PARAMS) uniform AOParams {
    mat4 projection;              // the camera's, for projecting sample points
    vec4 projectionScale;         // x = P[0][0], y = P[1][1], z = 1 for ortho, w = 0
    vec4 gbufferSize;             // w, h, 1/w, 1/h of the G-buffer
    vec4 targetSize;              // w, h, 1/w, 1/h of this pass's target
    vec4 params0;                 // x = radius (scene units), y = falloff k, z = strength, w = bias scale
    vec4 params1;                 // x = epsilon (HAAO), y = coarse factor, z = max far radius (px), w = 0
    ivec4 iparams;                // x = samples, y = neighbourhood (0 square, 1 random), z = mode, w = frame
    vec4 blurDirection;           // xy = texel step of this blur pass, z = depth sharpness
    vec4 kernel[256];             // SSAO sample offsets in the unit ball
};

// View-space position of a G-buffer pixel from its linear depth.
vec3 reconstructPosition(vec2 uv, float depth) {
    vec2 ndc = uv * 2.0 - 1.0;
    vec2 xy = projectionScale.z > 0.5 ? ndc / projectionScale.xy : ndc * depth / projectionScale.xy;
    return vec3(xy, -depth);
}

// Size in view space of one G-buffer pixel at this depth (sphere radii, blur scales).
float pixelFootprint(float depth) {
    float perUnit = 2.0 / (projectionScale.y * gbufferSize.y);
    return projectionScale.z > 0.5 ? perUnit : perUnit * depth;
}
