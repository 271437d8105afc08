// SSAO's pixel set-up and sample points, shared by the SSAO pass (ssao.frag) and the
// benchmarks' texel-fetch floor (fetchbound.frag): both set up a pixel and place every
// sample by exactly this code, so the floor fetches exactly the texels the pass fetches.
// Needs include/aoparams.glsl and include/ssaoparams.glsl first, and two compile-time
// constants (SSAOTechnique.h's ssaoDefines makes them; one program per pair):
//   SAMPLES  the sample count, 1..256 (a constant loop bound, which llvmpipe unrolls);
//   ORTHO    1 for an orthographic camera, 0 for a perspective one;
//   DEPTH_MIP (optional, 0 if absent) 1: far samples read the depth MIP chain
//            (DepthMipChain.h) at RTGI_TEX_AO_DEPTH_CHAIN, ssao.depthLevels levels.
//   DEINTERLEAVE (optional, 0 if absent) 1: samples read the depth layer of their pixel's
//            4x4 position (Deinterleave.h) at RTGI_TEX_AO_DEPTH_LAYERS, so they land on
//            the pixels (4x + i, 4y + j) of the pixel's own (i, j) = g & 3; 2 (or 0): the
//            full-resolution depth. (Which pixel a fragment is, is the caller's: ssao.frag.)
//
//     SSAOPixel p;
//     if (!ssaoPixel(p)) { background: no samples }      // or ssaoPixel(fragCoord, p)
//     for (int i = 0; i < SAMPLES; ++i) {
//         SSAOSample s;
//         bool valid = ssaoSample(p, i, s);              // false: behind the camera or off the screen
//         float sceneDepth = ssaoFetch(p, i, s);          // fetched either way
//     }
#ifndef SAMPLES
#error "ssaosamples.glsl needs SAMPLES (the sample count) defined"
#endif
#ifndef ORTHO
#error "ssaosamples.glsl needs ORTHO (1: orthographic camera, 0: perspective) defined"
#endif
#ifndef DEPTH_MIP
#define DEPTH_MIP 0
#endif
#ifndef DEINTERLEAVE
#define DEINTERLEAVE 0
#endif

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_AO_NOISE) uniform sampler2D noiseMap;
#if DEPTH_MIP
layout(binding = RTGI_TEX_AO_DEPTH_CHAIN) uniform sampler2D depthChain;   // levels 1.. (DepthMipChain.h)
#endif
#if DEINTERLEAVE == 1
layout(binding = RTGI_TEX_AO_DEPTH_LAYERS) uniform sampler2D depthLayers;   // 16 layers (Deinterleave.h)
#endif

struct SSAOPixel {
    ivec2 g;          // the G-buffer texel
    float depth;      // its linear depth
    vec3 P, N;        // view-space position and unit normal
    vec3 rnd;         // this pixel's unit reflection vector (the 4x4 noise tile)
    vec3 base;        // P + N * bias: the centre the samples are placed around
    float bias;       // scene units
    float radiusPixels;   // the AO radius in G-buffer pixels at this depth
};

struct SSAOSample {
    ivec2 texel;      // the G-buffer texel it projects to
    float depth;      // its own linear depth, -Q.z
};

// false for background (depth 0, or NaN): such a pixel takes no samples. fragCoord: the
// centre of the AO target's pixel (gl_FragCoord.xy unless the caller renders in another
// order, as deinterleaved SSAO does).
bool ssaoPixel(vec2 fragCoord, out SSAOPixel p) {
    ivec2 gsize = ivec2(gbufferSize.xy);
    p.g = clamp(ivec2(fragCoord * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    p.depth = texelFetch(depthMap, p.g, 0).r;
    if (!(p.depth > 0.0)) return false;
    p.P = reconstructPosition((vec2(p.g) + 0.5) * gbufferSize.zw, p.depth);
    vec3 N = texelFetch(normalMap, p.g, 0).xyz;
    p.N = dot(N, N) > 1e-12 ? normalize(N) : vec3(0.0, 0.0, 1.0);
    ivec2 shift = ivec2(ssao.noiseOffset & 3, (ssao.noiseOffset >> 2) & 3);
    vec3 rnd = texelFetch(noiseMap, (p.g + shift) & 3, 0).xyz * 2.0 - 1.0;
    p.rnd = dot(rnd, rnd) > 1e-6 ? normalize(rnd) : vec3(0.0, 0.0, 1.0);
    // A bias proportional to the radius and to float resolution at this depth.
    p.bias = max(ssao.bias * ssao.radius, 4e-7 * p.depth);
    p.base = p.P + p.N * p.bias;
    p.radiusPixels = ssao.radius / max(pixelFootprint(p.depth), 1e-12);
    return true;
}
bool ssaoPixel(out SSAOPixel p) { return ssaoPixel(gl_FragCoord.xy, p); }

// Sample i of the kernel, reflected about the pixel's random vector and into the normal's
// hemisphere, projected to a G-buffer texel. false when it lands behind the camera or off
// the screen, which SSAO counts as unoccluded. s.texel is set either way (clamped onto the
// G-buffer), so a caller fetches it without branching and masks the result instead: on a
// SIMD rasterizer (llvmpipe shades 8 or 16 pixels at once) a branch around the fetch costs
// more than the fetch it saves (measured: 6-19 % of the SSAO pass).
bool ssaoSample(SSAOPixel p, int i, out SSAOSample s) {
    vec3 o = reflect(ssao.kernel[i].xyz, p.rnd) * ssao.radius;
    o = dot(o, p.N) < 0.0 ? -o : o;
    vec3 Q = p.base + o;
    s.depth = -Q.z;
    // CCamera's projections are symmetric, so a view point Q lands on pixel
    //   px = Q.xy * (P00, P11) / w * size / 2 + size / 2,  w = -Q.z (perspective) or 1 (ortho),
    // which is projection * Q without the 16-term product. The factors are uniform
    // expressions the compiler takes out of the (unrolled) loop.
    vec2 halfSize = 0.5 * gbufferSize.xy;
    vec2 pixelScale = projectionScale.xy * halfSize;
#if ORTHO
    vec2 px = Q.xy * pixelScale + halfSize;
    bool inFront = true;
#else
    vec2 px = Q.xy * pixelScale * (1.0 / s.depth) + halfSize;   // garbage behind the camera: not valid, clamped
    bool inFront = s.depth > 0.0;
#endif
    s.texel = clamp(ivec2(px), ivec2(0), ivec2(gbufferSize.xy) - 1);
    return inFront && all(greaterThanEqual(px, vec2(0.0))) && all(lessThan(px, gbufferSize.xy));
}

// The depth at sample i's texel. With DEPTH_MIP, a sample whose kernel offset reaches 16
// pixels or more (its length |kernel[i]| times the radius in pixels: a reflection keeps
// the length, so neighbouring pixels mostly pick the same level and the branch stays
// coherent) reads level floor(log2(pixels)) - 3 of the chain, where texels hold one real
// surface point each, and s.texel becomes that point's full-resolution pixel (so the
// tangent-plane test is exact). With DEINTERLEAVE 1 the other samples read the pixel's
// depth layer at the layer pixel nearest s.texel (at most 2 pixels away in x and in y, 3
// in the outermost pixels), and s.texel becomes that pixel, for the same reason.
float ssaoFetch(SSAOPixel p, int i, inout SSAOSample s) {
#if DEPTH_MIP
    int level = clamp(int(log2(max(ssao.kernel[i].w * p.radiusPixels, 1.0))) - 3, 0, ssao.depthLevels - 1);
    if (level > 0) {
        // Level l's size and its first row in the atlas (the sum of the heights of 1 .. l-1).
        ivec2 size = max(ivec2(gbufferSize.xy) / 2, ivec2(1));
        int row = 0;
        for (int l = 2; l <= 4; ++l)
            if (l <= level) {
                row += size.y;
                size = max(size / 2, ivec2(1));
            }
        vec3 found = texelFetch(depthChain, min(s.texel >> level, size - 1) + ivec2(0, row), 0).xyz;
        s.texel = ivec2(found.yz);
        return found.x;
    }
#endif
#if DEINTERLEAVE == 1
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 layer = p.g & 3;
    ivec2 q = clamp((s.texel - layer + 2) >> 2, ivec2(0), (gsize - 1 - layer) >> 2);
    s.texel = 4 * q + layer;
    return texelFetch(depthLayers, layer * ((gsize + 3) >> 2) + q, 0).r;
#else
    return texelFetch(depthMap, s.texel, 0).r;
#endif
}
