#version 450 core
#include "include/slots.glsl"
// One direction of the separable Gaussian blur of the AO buffer (thesis 3.1.4 step 7),
// made to respect depth edges: a tap on another surface (relative depth difference
// beyond the sharpness) gets no weight, so occlusion does not bleed across silhouettes.
#include "include/aoparams.glsl"

// C++ mirror: BlurConstants in engine/ao/AOConstants.h.
layout(std140, binding = RTGI_BLOCK_BLUR) uniform Blur {
    vec4 blurDirection;           // xy = texel step of this pass, z = depth sharpness
};

layout(binding = RTGI_TEX_BLUR_INPUT) uniform sampler2D aoMap;
layout(binding = RTGI_TEX_BLUR_DEPTH) uniform sampler2D depthMap;

in vec2 uv;
out float occlusion;

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 asize = textureSize(aoMap, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float d0 = texelFetch(depthMap, g, 0).r;
    float centre = texelFetch(aoMap, p, 0).r;
    if (!(d0 > 0.0)) { occlusion = centre; return; }
    ivec2 step = ivec2(blurDirection.xy);
    float sharpness = blurDirection.z;
    const int R = 4;
    const float sigma = 2.0;
    float sum = 0.0, weight = 0.0;
    for (int i = -R; i <= R; ++i) {
        ivec2 q = clamp(p + step * i, ivec2(0), asize - 1);
        ivec2 qg = clamp(ivec2((vec2(q) + 0.5) * gbufferSize.xy / vec2(asize)), ivec2(0), gsize - 1);
        float d = texelFetch(depthMap, qg, 0).r;
        if (!(d > 0.0)) continue;
        float rel = (d - d0) / d0 * sharpness;
        float w = exp(-float(i * i) / (2.0 * sigma * sigma)) * exp(-rel * rel);
        sum += texelFetch(aoMap, q, 0).r * w;
        weight += w;
    }
    occlusion = weight > 0.0 ? sum / weight : centre;
}
