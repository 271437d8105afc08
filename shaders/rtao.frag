#version 450 core
#include "include/slots.glsl"
// Scene-space rays (--method rtao): the ray-traced reference's own rays
// (engine/reference/ReferenceAO.h), traced through the scene's BVH (include/bvh.glsl, filled
// in view space by engine/ao/CSceneRays.h) instead of the depth buffer, so nothing hidden or
// off screen is missed. Per pixel, `rays` cosine-weighted rays of length `radius` about the
// surface's geometric normal from the reference's origins (include/referencesurface.glsl); a
// ray that hits any triangle counts 1. Directions: include/hemisphererays.glsl's, new ones
// every frame, so an accumulation of frames converges to the reference.
#include "include/aoparams.glsl"
#include "include/rtaoparams.glsl"
#include "include/hemisphererays.glsl"
#include "include/bvh.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;

#include "include/referencesurface.glsl"

in vec2 uv;
layout(location = 0) out float occlusion;

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    occlusion = 0.0;
    ReferenceSurface s;
    if (!(rtao.radius > 0.0) || !referenceSurface(g, rtao.originOffset, s)) return;   // NaN guard, background
    HemisphereFrame frame = hemisphereFrame(s.normal);
    uvec2 rotation = pixelRotation(uint(g.x) + uint(g.y) * uint(gsize.x));
    int rays = clamp(rtao.rays, 1, 256);
    int hits = 0;
    for (int r = 0; r < rays; ++r) {
        uint index = rtao.frame * uint(rays) + uint(r);
        if (bvhOccluded(s.origin, cosineDirection(frame, sequencePoint(rotation, index)), s.eps, rtao.radius)) ++hits;
    }
    occlusion = clamp(rtao.strength * float(hits) / float(rays), 0.0, 1.0);
}
