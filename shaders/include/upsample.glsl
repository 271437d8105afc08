// The joint-bilateral upsample of a half-resolution AO buffer to a full-resolution pixel,
// shared by the composite and upsample.frag (the full-resolution AO for readers).
// Needs include/aoparams.glsl first, and optionally UPSAMPLE_SMOOTH (0 if absent).
//
// Half-resolution AO texel q was computed at G-buffer pixel 2q + 1 (the passes map a
// target pixel to the G-buffer pixel under its centre). A full-resolution pixel takes
// the texels around it, each weighted by
//  - a spatial tent. UPSAMPLE_SMOOTH 1, for raw AO (no blur, no denoise, no history): the
//    tent reaches 1.5 texels over 3x3 of them, centred on the pixel each texel was
//    computed at; the per-texel noise outweighs the detail a wider tent loses.
//    UPSAMPLE_SMOOTH 0, for AO a blur or denoise has already smoothed: the bilinear tent
//    over the 2x2 texels around the pixel, each texel placed half-way between the pixel it
//    was computed at and the centre of the 2x2 pixels it covers (a smoothed texel stands
//    for its neighbourhood as much as for its own pixel);
//  - plane distance: how far the texel's G-buffer point lies off this pixel's tangent
//    plane, in pixel footprints (a slanted floor keeps full weight, a wall behind a box's
//    edge gets little). For smoothed AO that weight never drops below one half: on a
//    silhouette the near surface's texels carry the method's own error there (a horizon
//    method over-occludes silhouette pixels), and letting the far side in dilutes it.
// Each choice is the one that lost least against plain bilinear upsampling on
// rtgi-tradeoff's fitting views (docs/benchmarks.md, "Accuracy before and after").
// There is no normal-agreement weight: occlusion is continuous across a crease (a floor
// and a wall meet with the same AO), so mixing across it loses nothing, and without it
// every method's half-resolution PSNR rose on the tradeoff's views.
// Texels without a surface get no weight. Where all weights vanish (a thin sliver
// none of the texels saw) the texel whose point lies nearest the plane is taken.
#ifndef UPSAMPLE_SMOOTH
#define UPSAMPLE_SMOOTH 0
#endif
#if UPSAMPLE_SMOOTH
const int kUpsampleSide = 3;          // texels a side
const float kUpsampleReach = 1.5;     // where the tent reaches 0, in texels
const float kUpsampleOrigin = 1.0;    // full-resolution pixel at which texel 0 sits
const float kUpsamplePlaneFloor = 0.0;  // the least plane weight
#else
const int kUpsampleSide = 2;
const float kUpsampleReach = 1.0;
const float kUpsampleOrigin = 0.75;
const float kUpsamplePlaneFloor = 0.5;
#endif

vec3 upsampleTexelPoint(sampler2D depthMap, ivec2 gp, out float depth) {
    depth = texelFetch(depthMap, gp, 0).r;
    return reconstructPosition((vec2(gp) + 0.5) * gbufferSize.zw, depth);
}

// g: the full-resolution pixel; P, N: its view-space point and unit normal.
float upsampleOcclusion(sampler2D aoMap, sampler2D depthMap, ivec2 g, vec3 P, vec3 N) {
    ivec2 asize = textureSize(aoMap, 0);
    ivec2 gsize = ivec2(gbufferSize.xy);
    vec2 s = (vec2(g) - kUpsampleOrigin) * 0.5;   // in texel units: texel q sits at 2q + origin
#if UPSAMPLE_SMOOTH
    ivec2 q0 = ivec2(floor(s + 0.5)) - 1;         // every texel within 1.5 of s
#else
    ivec2 q0 = ivec2(floor(s));
    // The 2x2 texels in one gather (its components: q0 + (0,1), (1,1), (1,0), (0,0)); the
    // clamp-to-edge sampler clamps them as the loop clamps q.
    vec4 gathered = textureGather(aoMap, (vec2(q0) + 1.0) / vec2(asize));
    float texelAO[4] = float[4](gathered.w, gathered.z, gathered.x, gathered.y);
#endif
    float footprint = pixelFootprint(-P.z);
    float sum = 0.0, weight = 0.0;
    float bestDistance = 1e30, best = 0.0;
    for (int k = 0; k < kUpsampleSide * kUpsampleSide; ++k) {
        ivec2 o = ivec2(k % kUpsampleSide, k / kUpsampleSide);
        vec2 tent = max(1.0 - abs(vec2(q0 + o) - s) * (1.0 / kUpsampleReach), 0.0);
        ivec2 q = clamp(q0 + o, ivec2(0), asize - 1);
        ivec2 gq = clamp(q * 2 + 1, ivec2(0), gsize - 1);
        float dq;
        vec3 Pq = upsampleTexelPoint(depthMap, gq, dq);
        if (!(dq > 0.0)) continue;
#if UPSAMPLE_SMOOTH
        float a = texelFetch(aoMap, q, 0).r;
#else
        float a = texelAO[k];
#endif
        float distance = abs(dot(N, Pq - P)) / footprint;
        if (distance < bestDistance) { bestDistance = distance; best = a; }
        float tolerance = 1.0 + 0.25 * length(vec2(gq - g));
        float plane = distance / tolerance;
        float w = tent.x * tent.y * mix(kUpsamplePlaneFloor, 1.0, exp(-plane * plane));
        sum += a * w;
        weight += w;
    }
    return weight > 1e-4 ? sum / weight : best;
}
