#version 450 core
#include "include/slots.glsl"
// The coarse buffer for HAAO's distant occluders: each texel keeps the view-space
// position of the nearest surface in its block (nearest, so thin foreground occluders
// are not averaged away; its own position, not the block centre's, so a slanted plane
// stays on its plane and does not occlude itself). w = linear depth, 0 = no surface.
#include "include/aoparams.glsl"
#include "include/haaoparams.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;

in vec2 uv;
out vec4 positionDepth;

void main() {
    int f = max(1, int(haao.coarseFactor));
    ivec2 base = ivec2(gl_FragCoord.xy) * f;
    ivec2 gsize = ivec2(gbufferSize.xy);
    float best = 0.0;
    ivec2 bestPixel = base;
    for (int y = 0; y < f; ++y)
        for (int x = 0; x < f; ++x) {
            ivec2 p = min(base + ivec2(x, y), gsize - 1);
            float d = texelFetch(depthMap, p, 0).r;
            if (d > 0.0 && (best == 0.0 || d < best)) {
                best = d;
                bestPixel = p;
            }
        }
    vec3 P = best > 0.0 ? reconstructPosition((vec2(bestPixel) + 0.5) * gbufferSize.zw, best) : vec3(0.0);
    positionDepth = vec4(P, best);
}
