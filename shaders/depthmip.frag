#version 450 core
#include "include/slots.glsl"
// One level of the depth MIP chain (engine/ao/DepthMipChain.h): each texel copies one texel
// of the level below, picked on a rotated grid so the chain keeps real depths (no average
// of a foreground and a background surface) and every 2x2 position is used somewhere.
layout(binding = RTGI_TEX_DEPTH_MIP_SOURCE) uniform sampler2D source;

out float depth;

void main() {
    ivec2 t = ivec2(gl_FragCoord.xy);
    ivec2 below = textureSize(source, 0);
    depth = texelFetch(source, min(ivec2(2 * t.x + (t.y & 1), 2 * t.y + (t.x & 1)), below - 1), 0).r;
}
