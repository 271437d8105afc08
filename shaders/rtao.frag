#version 450 core
#include "include/slots.glsl"
// Scene-space rays (--method rtao): the ray-traced reference's own rays
// (engine/reference/ReferenceAO.h), traced through the scene's BVH (include/bvh.glsl, filled
// in view space by engine/ao/CSceneRays.h) instead of the depth buffer, so nothing hidden or
// off screen is missed. Per pixel, `rays` cosine-weighted rays of length `radius` about the
// surface's geometric normal, from P + eps N and starting at t = eps, eps = originOffset *
// max(1, |P|inf); a ray that hits any triangle counts 1. Directions: include/hemisphererays.glsl's,
// new ones every frame, so an accumulation of frames converges to the reference.
//
// The surface is the reference's too (apps/tradeoff/ViewReference.h): P from the G-buffer's
// depth at the pixel centre, N the geometric normal of the nearest triangle along the eye
// ray through that centre at or beyond 99% of that depth, turned towards the camera. The
// G-buffer's normal is the interpolated shading normal: rays about it enter the surface
// wherever it bends away from the triangle's, so it is used only where the eye ray finds
// nothing (a silhouette pixel the rasteriser covered and the ray just missed).
#include "include/aoparams.glsl"
#include "include/rtaoparams.glsl"
#include "include/hemisphererays.glsl"
#include "include/bvh.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;

in vec2 uv;
layout(location = 0) out float occlusion;

vec3 surfaceNormal(ivec2 g, float depth, vec3 P) {
    bool ortho = projectionScale.z > 0.5;
    vec2 ndc = ((vec2(g) + 0.5) * gbufferSize.zw) * 2.0 - 1.0;
    vec3 origin = ortho ? vec3(P.xy, 0.0) : vec3(0.0);
    vec3 dir = ortho ? vec3(0.0, 0.0, -1.0) : vec3(ndc / projectionScale.xy, -1.0);   // t = depth
    BvhHit hit;
    if (bvhNearest(origin, dir, 0.99 * depth, 1e30, hit)) {
        vec3 n = bvhHitNormal(hit);
        return dot(n, dir) > 0.0 ? -n : n;
    }
    return texelFetch(normalMap, g, 0).xyz;
}

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthMap, g, 0).r;
    occlusion = 0.0;
    if (!(depth > 0.0) || !(rtao.radius > 0.0)) return;   // background, or NaN guard
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 N = surfaceNormal(g, depth, P);
    if (!(dot(N, N) > 1e-30)) return;   // a degenerate triangle, a NaN
    N = normalize(N);
    float eps = rtao.originOffset * max(1.0, max(abs(P.x), max(abs(P.y), abs(P.z))));
    vec3 origin = P + N * eps;
    HemisphereFrame frame = hemisphereFrame(N);
    uvec2 rotation = pixelRotation(uint(g.x) + uint(g.y) * uint(gsize.x));
    int rays = clamp(rtao.rays, 1, 256);
    int hits = 0;
    for (int r = 0; r < rays; ++r) {
        uint index = rtao.frame * uint(rays) + uint(r);
        if (bvhOccluded(origin, cosineDirection(frame, sequencePoint(rotation, index)), eps, rtao.radius)) ++hits;
    }
    occlusion = clamp(rtao.strength * float(hits) / float(rays), 0.0, 1.0);
}
