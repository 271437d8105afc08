#version 450 core
#include "include/slots.glsl"
// Levels 1.. of the hierarchical march's bound (engine/ao/NearestSurfaceChain.h), stacked
// from the bottom of one atlas: a texel of level l is the least of level 0 over its cell of
// 2^l x 2^l pixels (fewer at the right and top edges). Each texel reads level 0 directly, so
// every level costs about one read per pixel and the pass is one draw.
#include "include/aoparams.glsl"

layout(binding = RTGI_TEX_NEAREST_SOURCE) uniform sampler2D nearestMap;

out float nearest;

const int MAX_LEVEL = 6;

void main() {
    ivec2 p = ivec2(gl_FragCoord.xy);
    ivec2 size0 = ivec2(gbufferSize.xy);
    int level = 0, row = 0;
    for (int l = 1; l <= MAX_LEVEL && level == 0; ++l) {
        int h = (size0.y + (1 << l) - 1) >> l;
        if (p.y < row + h) level = l;
        else row += h;
    }
    nearest = 1e30;
    if (level == 0 || p.x >= (size0.x + (1 << level) - 1) >> level) return;   // above the top level, or beside a narrower one
    ivec2 first = ivec2(p.x, p.y - row) << level;
    ivec2 last = min(first + (1 << level), size0);
    for (int y = first.y; y < last.y; ++y)
        for (int x = first.x; x < last.x; ++x) nearest = min(nearest, texelFetch(nearestMap, ivec2(x, y), 0).r);
}
