#version 450 core
#include "include/slots.glsl"
// Hybrid rays (--method hybrid): each of rtao's rays (the reference's, from the reference's
// surface: include/referencesurface.glsl) is first marched through the depth buffer as ssrt
// marches it (include/screenrays.glsl), and handed to the scene's BVH only where the screen
// cannot answer: the ray leaves the view, or passes behind a depth sample by more than the
// thickness, and hits nothing on screen; every ray of a pixel at a silhouette (a neighbour's
// depth differs from its own by more than the thickness, or is background) goes to the BVH
// at once, since the screen holds neither side of the edge well. A ray that hits on screen
// counts 1 without tracing; one the screen sees clear counts 0.
//
// The pass counts its rays and those it handed over in a storage buffer (one atomic add of
// each a pixel), so the renderer can say what fraction of rtao's work it did.
#include "include/aoparams.glsl"
#include "include/ssrtparams.glsl"   // its thickness and steps are hybridThickness, hybridSteps
#include "include/hemisphererays.glsl"
#include "include/bvh.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_AO_NEAREST) uniform sampler2D nearestMap;
layout(binding = RTGI_TEX_AO_NEAREST_CHAIN) uniform sampler2D nearestChain;
layout(std430, binding = RTGI_BUF_HYBRID_COUNTS) buffer HybridCounts {
    uint castRays;
    uint tracedRays;
};

#include "include/screenrays.glsl"
#include "include/referencesurface.glsl"

in vec2 uv;
layout(location = 0) out float occlusion;

bool atSilhouette(ivec2 g, float depth, float thickness) {
    ivec2 last = ivec2(gbufferSize.xy) - 1;
    const ivec2 around[4] = ivec2[4](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1));
    for (int k = 0; k < 4; ++k) {
        float d = texelFetch(depthMap, clamp(g + around[k], ivec2(0), last), 0).r;
        if (!(d > 0.0) || abs(d - depth) > thickness) return true;
    }
    return false;
}

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    occlusion = 0.0;
    ReferenceSurface s;
    if (!(ssrt.radius > 0.0) || !referenceSurface(g, ssrt.originOffset, s)) return;   // NaN guard, background
    bool silhouette = atSilhouette(g, -s.position.z, ssrt.thickness);
    HemisphereFrame frame = hemisphereFrame(s.normal);
    uvec2 rotation = pixelRotation(uint(g.x) + uint(g.y) * uint(gsize.x));
    int rays = clamp(ssrt.rays, 1, 256);
    int hits = 0, traced = 0;
    for (int r = 0; r < rays; ++r) {
        uint index = ssrt.frame * uint(rays) + uint(r);
        vec3 dir = cosineDirection(frame, sequencePoint(rotation, index));
        float jitter = float(hash(index ^ rotation.x) >> 8) * (1.0 / 16777216.0);
        int answer = silhouette ? SCREEN_UNKNOWN : marchScreen(s.origin, dir, ssrt.radius, ssrt.thickness, ssrt.maxSteps, jitter, ssrt.depthLevels);
        if (answer == SCREEN_UNKNOWN) {
            ++traced;
            if (bvhOccluded(s.origin, dir, s.eps, ssrt.radius)) ++hits;
        } else if (answer == SCREEN_HIT) {
            ++hits;
        }
    }
    atomicAdd(castRays, uint(rays));
    atomicAdd(tracedRays, uint(traced));
    occlusion = clamp(ssrt.strength * float(hits) / float(rays), 0.0, 1.0);
}
