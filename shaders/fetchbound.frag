#version 450 core
#include "include/slots.glsl"
// Benchmark-only: the texture-fetch limit of the SSAO pass (rtgi-bench, docs/benchmarks.md).
// It reads exactly what ssao.frag reads, from the same G-buffer textures, and nothing
// else: depth (R32F), normal (RGBA16F) and the 4x4 noise at the pixel, then one depth
// texel per sample at a pseudo-random offset inside the disc the AO sphere projects to
// at this depth (so the texel cache sees the same spread as SSAO's samples). The only
// math is what addressing needs: an integer hash per sample and the footprint. The AO
// pass's time divided by this pass's time says how far the AO math is above the cost of
// its memory traffic.
#include "include/aoparams.glsl"
#include "include/ssaoparams.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_AO_NOISE) uniform sampler2D noiseMap;

in vec2 uv;
out float occlusion;

uint hash(uint x) {   // a cheap integer mix (xorshift-multiply); quality is not the point
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    return x;
}

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthMap, g, 0).r;
    if (!(depth > 0.0)) { occlusion = 0.0; return; }   // SSAO skips the background too
    float acc = texelFetch(normalMap, g, 0).x + texelFetch(noiseMap, g & 3, 0).x;
    // The AO sphere's radius in G-buffer pixels at this depth (SSAO's projected spread).
    float rpx = ssao.radius / max(pixelFootprint(depth), 1e-12);
    int samples = clamp(ssao.samples, 1, 256);
    uint seed = uint(g.x) * 1973u + uint(g.y) * 9277u;
    for (int i = 0; i < samples; ++i) {
        uint h = hash(seed + uint(i) * 26699u);
        vec2 o = vec2(float(h & 0xffffu), float(h >> 16)) * (2.0 / 65535.0) - 1.0;
        ivec2 sg = clamp(g + ivec2(o * rpx), ivec2(0), gsize - 1);
        acc += texelFetch(depthMap, sg, 0).r;
    }
    occlusion = acc * 1e-9;   // keeps every fetch live
}
