#version 450 core
#include "include/slots.glsl"
// Screen-space rays: the screen-space limit's own algorithm (engine/reference/ScreenSpaceLimit.h)
// on the GPU. Per pixel, `rays` cosine-weighted rays of length `radius` leave the surface and
// are marched through the depth buffer (include/screenrays.glsl); a ray is occluded where the
// march hits, and what the screen cannot answer (the ray leaves the view) is unoccluded.
//
// Directions: include/hemisphererays.glsl's, so frames 0..k-1 together are k * rays
// well-spread rays and an accumulation of frames converges to the limit's image.
#include "include/aoparams.glsl"
#include "include/ssrtparams.glsl"
#include "include/hemisphererays.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_AO_NEAREST) uniform sampler2D nearestMap;
layout(binding = RTGI_TEX_AO_NEAREST_CHAIN) uniform sampler2D nearestChain;

#include "include/screenrays.glsl"

in vec2 uv;
layout(location = 0) out float occlusion;

void main() {
    ivec2 gsize = ivec2(gbufferSize.xy);
    ivec2 g = clamp(ivec2(gl_FragCoord.xy * gbufferSize.xy * targetSize.zw), ivec2(0), gsize - 1);
    float depth = texelFetch(depthMap, g, 0).r;
    occlusion = 0.0;
    if (!(depth > 0.0) || !(ssrt.radius > 0.0)) return;   // background, or NaN guard
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 N = texelFetch(normalMap, g, 0).xyz;
    if (!(dot(N, N) > 1e-12)) return;
    N = normalize(N);
    HemisphereFrame frame = hemisphereFrame(N);
    vec3 origin = P + N * (ssrt.originOffset * max(1.0, max(abs(P.x), max(abs(P.y), abs(P.z)))));

    uint pixel = uint(g.x) + uint(g.y) * uint(gsize.x);
    uvec2 rotation = pixelRotation(pixel);
    int rays = clamp(ssrt.rays, 1, 256);
    int hits = 0;
    for (int r = 0; r < rays; ++r) {
        uint index = ssrt.frame * uint(rays) + uint(r);
        vec3 dir = cosineDirection(frame, sequencePoint(rotation, index));
        float jitter = float(hash(index ^ rotation.x) >> 8) * (1.0 / 16777216.0);
        if (marchScreen(origin, dir, ssrt.radius, ssrt.thickness, ssrt.maxSteps, jitter, ssrt.depthLevels) == SCREEN_HIT) ++hits;
    }
    occlusion = clamp(ssrt.strength * float(hits) / float(rays), 0.0, 1.0);
}
