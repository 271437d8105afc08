#version 450 core
#include "include/slots.glsl"
// The AO buffer put back together from the 16 layers deinterleaved SSAO rendered
// (engine/ao/Deinterleave.h): AO pixel a is texel a >> 2 of layer a & 3, whose origin in
// the atlas is (a & 3) * ceil(size / 4).
#include "include/aoparams.glsl"

layout(binding = RTGI_TEX_REINTERLEAVE_LAYERS) uniform sampler2D layers;

out float occlusion;

void main() {
    ivec2 a = ivec2(gl_FragCoord.xy);
    ivec2 layerSize = (ivec2(targetSize.xy) + 3) >> 2;
    occlusion = texelFetch(layers, (a & 3) * layerSize + (a >> 2), 0).r;
}
