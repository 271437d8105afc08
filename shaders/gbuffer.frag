#version 450 core
#include "include/slots.glsl"
// Writes the ND-buffer (view-space normal and linear depth) and albedo.
//   target 0: normal.xyz (view space, unit), w = Phong exponent / 1000
//   target 1: linear depth = distance along -Z in view space (0 means "no surface")
//   target 2: albedo.rgb, a = specular strength
//   target 3 (MOTION 1: the frame has one, for temporal AO): motion. xy = the texture-space offset
//            from where this surface was the last frame to where it is (uv - previous
//            uv), z = its last linear depth over this one (1: no change in depth)
// Linear depth goes to its own 32-bit float target whatever the normal precision: it is
// what AO compares, and fp16 would hold nothing beyond 65504 units.
#include "include/frame.glsl"

in vec3 viewPosition;
in vec3 viewNormal;
in vec2 texcoord;
#if MOTION
in vec4 currentClip;
in vec4 previousClip;
in float previousDepth;
#endif

layout(binding = RTGI_TEX_DIFFUSE) uniform sampler2D diffuseMap;

layout(location = 0) out vec4 outNormal;
layout(location = 1) out float outDepth;
layout(location = 2) out vec4 outAlbedo;
#if MOTION
layout(location = 3) out vec4 outMotion;
#endif

void main() {
    vec3 N = viewNormal;
    float len = length(N);
    // A degenerate triangle or a zero normal in the file: face the camera rather than NaN.
    N = len > 1e-20 ? N / len : vec3(0.0, 0.0, 1.0);
    if (!gl_FrontFacing) N = -N;
    vec3 albedo = diffuseOpacity.rgb;
    if (flags.x != 0) albedo *= texture(diffuseMap, texcoord).rgb;
    outNormal = vec4(N, clamp(specularShininess.a, 0.0, 1000.0) / 1000.0);
    outDepth = max(-viewPosition.z, 1e-30);
    outAlbedo = vec4(albedo, clamp(dot(specularShininess.rgb, vec3(0.3333)), 0.0, 1.0));
#if MOTION
    // A point behind the last frame's camera has no previous position: no motion, the
    // history's depth test rejects it.
    vec2 now = currentClip.xy / currentClip.w;
    vec2 before = previousClip.w > 1e-20 ? previousClip.xy / previousClip.w : now;
    outMotion = vec4((now - before) * 0.5, clamp(previousDepth / outDepth, 0.0, 1e4), 0.0);
#endif
}
