#version 450 core
#include "include/slots.glsl"
// The G-buffer's linear depth split into 16 quarter-size layers (engine/ao/Deinterleave.h):
// layer (i, j) holds the pixels (4x + i, 4y + j) and sits in the atlas at (i, j) * layerSize,
// layerSize = ceil(size / 4). Texels of a layer past the G-buffer's edge (odd sizes) hold 0;
// a reader clamps to the layer's own pixels and never reads them.
#include "include/aoparams.glsl"

layout(binding = RTGI_TEX_DEINTERLEAVE_SOURCE) uniform sampler2D depthMap;

out float depth;

void main() {
    ivec2 size = ivec2(gbufferSize.xy);
    ivec2 layerSize = (size + 3) >> 2;
    ivec2 t = ivec2(gl_FragCoord.xy);
    ivec2 layer = t / layerSize;
    ivec2 g = 4 * (t - layer * layerSize) + layer;
    depth = all(lessThan(g, size)) ? texelFetch(depthMap, g, 0).r : 0.0;
}
