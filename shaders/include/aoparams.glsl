// The view every AO pass shares (std140; C++ mirror: AOViewConstants in engine/ao/AOConstants.h).
// A pass's own constants are a block of its own (SSAOParams, HAAOParams, Blur) at
// RTGI_BLOCK_AO_PASS.
#include "slots.glsl"
layout(std140, binding = RTGI_BLOCK_AO_VIEW) uniform AOView {
    mat4 projection;              // the camera's, for projecting sample points
    vec4 projectionScale;         // x = P[0][0], y = P[1][1], z = 1 for ortho, w = 0
    vec4 gbufferSize;             // w, h, 1/w, 1/h of the G-buffer
    vec4 targetSize;              // w, h, 1/w, 1/h of this pass's target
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
