#version 450 core
#include "include/slots.glsl"
// The depth MIP chain's atlas (engine/ao/DepthMipChain.h): levels 1..4 stacked from the
// bottom, each texel following the rotated-grid picks, (2x + (y & 1), 2y + (x & 1)) per
// level, down to one G-buffer pixel, whose depth and coordinates it keeps. Real depths, no
// average of a foreground and a background surface; every 2x2 position is used somewhere.
#include "include/aoparams.glsl"

layout(binding = RTGI_TEX_DEPTH_MIP_SOURCE) uniform sampler2D depthMap;

out vec4 texel;   // depth, x and y of its full-resolution pixel

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size[5];
    size[0] = ivec2(gbufferSize.xy);
    for (int l = 1; l < 5; ++l) size[l] = max(size[l - 1] / 2, ivec2(1));
    int level = 0, row = 0;
    for (int l = 1; l < 5 && level == 0; ++l) {
        if (p.y < row + size[l].y) level = l;
        else row += size[l].y;
    }
    if (level == 0 || p.x >= size[level].x) { texel = vec4(0.0); return; }   // beside a narrower level
    ivec2 t = ivec2(p.x, p.y - row);
    for (int l = level; l > 0; --l) t = min(ivec2(2 * t.x + (t.y & 1), 2 * t.y + (t.x & 1)), size[l - 1] - 1);
    texel = vec4(texelFetch(depthMap, t, 0).r, vec2(t), 0.0);
}
