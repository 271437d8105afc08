#version 450 core
#include "include/slots.glsl"
// One direction of the separable depth-aware Gaussian blur of the AO buffer
// (include/blurtaps.glsl). BLUR_HORIZONTAL: reads the technique's AO and the G-buffer
// depth, writes (occlusion, depth) pairs; otherwise reads the pairs and writes occlusion.
#include "include/aoparams.glsl"
#include "include/blurtaps.glsl"

// C++ mirror: BlurConstants in engine/ao/AOConstants.h.
layout(std140, binding = RTGI_BLOCK_BLUR) uniform Blur {
    vec4 blurDirection;           // xy = texel step of this pass, z = depth sharpness
};

layout(binding = RTGI_TEX_BLUR_INPUT) uniform sampler2D aoMap;
layout(binding = RTGI_TEX_BLUR_DEPTH) uniform sampler2D depthMap;

in vec2 uv;
#ifdef BLUR_HORIZONTAL
out vec2 occlusionDepth;
#else
out float occlusion;
#endif

#ifdef BLUR_HORIZONTAL
void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 asize = textureSize(aoMap, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float d0 = texelFetch(depthMap, g, 0).r;
    float centre = texelFetch(aoMap, p, 0).r;
    if (!(d0 > 0.0)) { occlusionDepth = vec2(centre, d0); return; }
    float sharpness = blurDirection.z;
    float sum = 0.0, weight = 0.0;
    for (int i = -BLUR_RADIUS; i <= BLUR_RADIUS; ++i) {
        ivec2 q = ivec2(clamp(p.x + i, 0, asize.x - 1), p.y);
        ivec2 qg = clamp(ivec2((vec2(q) + 0.5) * gbufferSize.xy / vec2(asize)), ivec2(0), gsize - 1);
        float d = texelFetch(depthMap, qg, 0).r;
        if (!(d > 0.0)) continue;
        float w = blurWeight(i, d, d0, sharpness);
        sum += texelFetch(aoMap, q, 0).r * w;
        weight += w;
    }
    occlusionDepth = vec2(weight > 0.0 ? sum / weight : centre, d0);
}
#else
void main() { occlusion = blurPairs(aoMap, ivec2(gl_FragCoord.xy), blurDirection.z); }
#endif
