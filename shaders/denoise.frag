#version 450 core
#include "include/slots.glsl"
// One level of the edge-aware denoise of the AO buffer: an à-trous ("with holes") 3x3
// binomial kernel (1 2 1) whose taps lie `step` pixels apart, run at steps 1 and 2 so two
// passes cover a 7x7 footprint (more than the 4x4 noise tile of SSAO) at 18 taps. Each tap is weighted by the geometry of the
// G-buffer (a joint-bilateral filter), so occlusion stays on the surface it belongs to:
//  - plane distance: how far the tap's view-space point lies off the centre's tangent
//    plane, in units of the centre's pixel footprint, allowed to grow slowly (a quarter
//    per pixel) with the tap's distance for curved surfaces. A slanted floor keeps full
//    weight (its points lie in the plane); a far wall behind a pillar's edge lies tens of
//    footprints off the pillar's plane and gets none;
//  - normal agreement: pow(max(dot(N0, Nq), 0), 32), so a crease does not smear.
// What it cannot keep: where occlusion rises steeply towards a plane's own border (the
// dark line along a crease) the taps beyond the border get no weight, so the kernel is
// one-sided there and the peak comes out lower; the short reach keeps that small.
// Taps without a surface get no weight; a pixel without one keeps its value.
#include "include/aoparams.glsl"

// C++ mirror: DenoiseConstants in engine/ao/CAODenoiser.cpp.
layout(std140, binding = RTGI_BLOCK_DENOISE) uniform Denoise {
    vec4 denoiseStep;             // x = tap spacing in AO pixels, y = plane tolerance in footprints
};

layout(binding = RTGI_TEX_DENOISE_INPUT) uniform sampler2D aoMap;
layout(binding = RTGI_TEX_DENOISE_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_DENOISE_NORMAL) uniform sampler2D normalMap;

in vec2 uv;
out float occlusion;

ivec2 gbufferPixel(ivec2 q, ivec2 asize, ivec2 gsize) {
    return clamp(ivec2((vec2(q) + 0.5) * gbufferSize.xy / vec2(asize)), ivec2(0), gsize - 1);
}


void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 asize = textureSize(aoMap, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    float centre = texelFetch(aoMap, p, 0).r;
    ivec2 g = gbufferPixel(p, asize, gsize);
    float d0 = texelFetch(depthMap, g, 0).r;
    if (!(d0 > 0.0)) { occlusion = centre; return; }
    vec3 P0 = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, d0);
    // gbuffer.frag writes unit normals; a tap's is dotted as stored (fp16: within 1e-3).
    vec3 N0 = texelFetch(normalMap, g, 0).xyz;
    N0 = dot(N0, N0) > 1e-12 ? normalize(N0) : vec3(0.0, 0.0, 1.0);
    float planeP0 = dot(P0, N0);
    int step = max(1, int(denoiseStep.x));
    // One AO pixel spans this many G-buffer pixels (2 at half resolution).
    float aoPixel = gbufferSize.x / float(asize.x);
    float tolerance = denoiseStep.y * pixelFootprint(d0) * aoPixel;
    const float kernel[2] = float[2](0.5, 0.25);
    float sum = 0.0, weight = 0.0;
    for (int y = -1; y <= 1; ++y)
        for (int x = -1; x <= 1; ++x) {
            ivec2 q = p + ivec2(x, y) * step;
            if (any(lessThan(q, ivec2(0))) || any(greaterThanEqual(q, asize))) continue;
            ivec2 qg = gbufferPixel(q, asize, gsize);
            float d = texelFetch(depthMap, qg, 0).r;
            if (!(d > 0.0)) continue;
            vec3 P = reconstructPosition((vec2(qg) + 0.5) * gbufferSize.zw, d);
            float plane = abs(dot(P, N0) - planeP0) / (tolerance * (1.0 + 0.25 * float(step) * length(vec2(x, y))));
            // pow(max(dot, 0), 32) as five squarings.
            float wn = max(dot(N0, texelFetch(normalMap, qg, 0).xyz), 0.0);
            wn *= wn; wn *= wn; wn *= wn; wn *= wn; wn *= wn;
            float w = kernel[abs(x)] * kernel[abs(y)] * wn * exp(-plane * plane);
            sum += texelFetch(aoMap, q, 0).r * w;
            weight += w;
        }
    occlusion = weight > 0.0 ? sum / weight : centre;
}
