#version 450 core
#include "include/slots.glsl"
// Screen-space ambient occlusion, thesis 3.1.4 (after Crytek, Mittring 2007):
//  recover the eye-space position P from depth; place sample points inside and on a
//  sphere of the AO radius around it; reflect each about a per-pixel random vector from a
//  4x4 noise texture (the "random reflection trick" against banding), and into the
//  normal's hemisphere; project to texture space; compare depths; a sample behind the
//  visible surface occludes with the quadratic falloff 1 / (1 + zd^2 k).
// Fixes to the thesis's listing, kept as the method's spirit:
//  - zd is measured in units of the radius, so k means the same at radius 1e-4 and 1e4;
//  - the surface found at a sample's pixel must rise above P's tangent plane: a plane
//    cannot occlude itself however steeply it is seen (the classic self-occlusion
//    artefact), and an unoccluded plane reads 0;
//  - samples that project behind the camera or off the screen count as unoccluded.
#include "include/aoparams.glsl"
#include "include/ssaoparams.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_AO_NOISE) uniform sampler2D noiseMap;

in vec2 uv;
out float occlusion;

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthMap, g, 0).r;
    if (!(depth > 0.0)) { occlusion = 0.0; return; }   // background, or NaN guard
    vec2 puv = (vec2(g) + 0.5) * gbufferSize.zw;
    vec3 P = reconstructPosition(puv, depth);
    vec3 N = texelFetch(normalMap, g, 0).xyz;
    N = dot(N, N) > 1e-12 ? normalize(N) : vec3(0.0, 0.0, 1.0);
    ivec2 shift = ivec2(ssao.noiseOffset & 3, (ssao.noiseOffset >> 2) & 3);
    vec3 rnd = texelFetch(noiseMap, (g + shift) & 3, 0).xyz * 2.0 - 1.0;
    rnd = dot(rnd, rnd) > 1e-6 ? normalize(rnd) : vec3(0.0, 0.0, 1.0);

    float radius = ssao.radius;
    float k = ssao.falloff;
    // A bias proportional to the radius and to float resolution at this depth.
    float bias = max(ssao.bias * radius, 4e-7 * depth);
    int samples = clamp(ssao.samples, 1, 256);
    // Loop invariants hoisted for speed (the loop is the whole cost of the pass):
    // CCamera's projections are symmetric, so a view point Q lands on pixel
    //   px = Q.xy * (P00, P11) / w * size / 2 + size / 2,  w = -Q.z (perspective) or 1 (ortho),
    // which is projection * Q without the 16-term product.
    bool ortho = projectionScale.z > 0.5;
    vec2 halfSize = 0.5 * gbufferSize.xy;
    vec2 pixelScale = projectionScale.xy * halfSize;
    vec3 base = P + N * bias;
    float sum = 0.0;
    for (int i = 0; i < samples; ++i) {
        vec3 s = reflect(ssao.kernel[i].xyz, rnd) * radius;
        if (dot(s, N) < 0.0) s = -s;
        vec3 Q = base + s;
        float w = ortho ? 1.0 : -Q.z;
        if (!(w > 0.0)) continue;
        vec2 px = Q.xy * pixelScale / w + halfSize;
        if (any(lessThan(px, vec2(0.0))) || any(greaterThanEqual(px, gbufferSize.xy))) continue;
        ivec2 sg = min(ivec2(px), gsize - 1);
        float sceneDepth = texelFetch(depthMap, sg, 0).r;
        float zd = -Q.z - sceneDepth;
        if (!(sceneDepth > 0.0) || zd <= 0.0) continue;
        vec3 S = reconstructPosition((vec2(sg) + 0.5) * gbufferSize.zw, sceneDepth);
        if (dot(S - P, N) <= bias) continue;
        float z = zd / radius;
        sum += 1.0 / (1.0 + z * z * k);
    }
    occlusion = clamp(ssao.strength * sum / float(samples), 0.0, 1.0);
}
