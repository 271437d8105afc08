#version 450 core
#include "include/slots.glsl"
// Level 0 of the hierarchical march's bound (engine/ao/NearestSurfaceChain.h): per G-buffer
// pixel, the nearest depth its surface has for any sample landing in it
// (include/screensurface.glsl's nearestSurfaceInPixel).
#include "include/aoparams.glsl"

layout(binding = RTGI_TEX_AO_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_AO_DEPTH) uniform sampler2D depthMap;

#include "include/screensurface.glsl"

out float nearest;

void main() {
    ivec2 g = ivec2(gl_FragCoord.xy);
    nearest = nearestSurfaceInPixel(g, texelFetch(depthMap, g, 0).r);
}
