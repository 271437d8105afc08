#version 450 core
#include "include/slots.glsl"
// The half-resolution AO buffer brought to full resolution by the composite's
// joint-bilateral upsample (include/upsample.glsl), for readers of the AO (readbacks,
// rtgi-tradeoff) and the unfused frame. The target is the G-buffer's size.
#include "include/aoparams.glsl"
#include "include/upsample.glsl"

layout(binding = RTGI_TEX_UPSAMPLE_AO) uniform sampler2D aoMap;
layout(binding = RTGI_TEX_UPSAMPLE_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_UPSAMPLE_NORMAL) uniform sampler2D normalMap;

in vec2 uv;
out float occlusion;

void main() {
    ivec2 g = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(depthMap, g, 0).r;
    vec4 nm = texelFetch(normalMap, g, 0);
    if (!(depth > 0.0)) { occlusion = texelFetch(aoMap, clamp(g / 2, ivec2(0), textureSize(aoMap, 0) - 1), 0).r; return; }
    vec3 N = dot(nm.xyz, nm.xyz) > 1e-12 ? normalize(nm.xyz) : vec3(0.0, 0.0, 1.0);
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    occlusion = upsampleOcclusion(aoMap, depthMap, g, P, N);
}
