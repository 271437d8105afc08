#version 450 core
#include "include/slots.glsl"
// Phong composite in view space (thesis: Color * (1 - Occlusion)). Ambient light is
// attenuated by the AO; with the "AO on all light" option the direct light is too.
// Lights arrive in view space, computed on the CPU in double precision.
//
// Specialised at compile time (CAORenderer keeps one program per combination it meets),
// because on a CPU rasterizer every branch and loop bound left to run time is paid per
// pixel:
//   VIEW_MODE        0 final, 1 AO only, 2 normals, 3 depth, 4 albedo, 5 bent normals (DebugView)
//   BENT_SOURCE      1: the AO texture is the technique's bent normals (VIEW_MODE 5), 0: none
//                    are made and view 5 shows the normals
//   AO_SOURCE        0 none; 1 a full-resolution AO buffer; 2 the blur's horizontal pairs,
//                    the vertical taps done here (include/blurtaps.glsl); 3 a
//                    half-resolution AO buffer, upsampled here (include/upsample.glsl); 4 the
//                    denoise's last-but-one level, the last level's taps done here
//                    (include/denoisetaps.glsl, DENOISE_STEP, DENOISE_TOLERANCE)
//   LIGHT_COUNT      0 .. MAX_LIGHTS
//   AO_ON_ALL_LIGHT, MULTI_BOUNCE   0 or 1
//   BLUR_SHARPNESS   the blur's depth sharpness (AO_SOURCE 2)
#include "include/aoparams.glsl"
#include "include/blurtaps.glsl"
#include "include/upsample.glsl"
#include "include/denoisetaps.glsl"

#define MAX_LIGHTS 8
layout(std140, binding = RTGI_BLOCK_COMPOSITE) uniform Composite {
    vec4 lightPositionRange[MAX_LIGHTS];  // view xyz, w = range
    vec4 lightColor[MAX_LIGHTS];          // rgb * intensity
    ivec4 lightCount;                     // x (LIGHT_COUNT is what is drawn)
    vec4 ambient;                         // rgb, a = strength
    ivec4 flags;                          // x = AO present, y = AO on all light, z = view mode, w = multi-bounce
    vec4 background;
};

layout(binding = RTGI_TEX_COMPOSITE_ALBEDO) uniform sampler2D albedoMap;
layout(binding = RTGI_TEX_COMPOSITE_NORMAL) uniform sampler2D normalMap;
layout(binding = RTGI_TEX_COMPOSITE_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_COMPOSITE_AO) uniform sampler2D aoMap;

in vec2 uv;
out vec4 fragColor;

// GTAO's fit (Jimenez et al. 2016) of the visibility with interreflections between
// surfaces of this albedo to the visibility without.
vec3 multiBounce(float visibility, vec3 albedo) {
    vec3 a = 2.0404 * albedo - 0.3324, b = -4.7951 * albedo + 0.6417, c = 2.7552 * albedo + 0.6903;
    return max(vec3(visibility), ((visibility * a + b) * visibility + c) * visibility);
}

vec3 unitNormal(vec4 nm) { return dot(nm.xyz, nm.xyz) > 1e-12 ? normalize(nm.xyz) : vec3(0.0, 0.0, 1.0); }

// Occlusion at pixel g; N and P are needed by the upsample only (a pixel without a
// surface takes the texel under it).
float occlusionAt(ivec2 g, float depth, vec4 nm) {
#if AO_SOURCE == 1
    return clamp(texelFetch(aoMap, g, 0).r, 0.0, 1.0);
#elif AO_SOURCE == 2
    return clamp(blurPairs(aoMap, g, BLUR_SHARPNESS), 0.0, 1.0);
#elif AO_SOURCE == 4
    return clamp(denoiseTaps(aoMap, depthMap, normalMap, g, DENOISE_STEP, DENOISE_TOLERANCE), 0.0, 1.0);
#elif AO_SOURCE == 3
    if (!(depth > 0.0)) return clamp(texelFetch(aoMap, clamp(g / 2, ivec2(0), textureSize(aoMap, 0) - 1), 0).r, 0.0, 1.0);
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    return clamp(upsampleOcclusion(aoMap, depthMap, g, P, unitNormal(nm)), 0.0, 1.0);
#else
    return 0.0;
#endif
}

void main() {
    ivec2 g = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(depthMap, g, 0).r;
#if VIEW_MODE == 1
    // AO only (visibility), background included.
#if AO_SOURCE == 3
    vec4 nm = depth > 0.0 ? texelFetch(normalMap, g, 0) : vec4(0.0);
#else
    vec4 nm = vec4(0.0);
#endif
    fragColor = vec4(vec3(1.0 - occlusionAt(g, depth, nm)), 1.0);
#else
    if (!(depth > 0.0)) { fragColor = background; return; }
    vec4 nm = texelFetch(normalMap, g, 0);
    vec3 N = unitNormal(nm);
#if VIEW_MODE == 2
    fragColor = vec4(N * 0.5 + 0.5, 1.0);                         // normals
#elif VIEW_MODE == 3
    fragColor = vec4(vec3(1.0 / (1.0 + depth * 0.05)), 1.0);      // depth
#elif VIEW_MODE == 4
    fragColor = vec4(texelFetch(albedoMap, g, 0).rgb, 1.0);       // albedo
#elif VIEW_MODE == 5 && BENT_SOURCE
    // Bent normals, at the AO's resolution (the texel under this pixel).
    ivec2 bsize = textureSize(aoMap, 0);
    vec4 bent = texelFetch(aoMap, clamp(g * bsize / ivec2(gbufferSize.xy), ivec2(0), bsize - 1), 0);
    fragColor = vec4((bent.w > 0.5 ? bent.xyz : N) * 0.5 + 0.5, 1.0);
#elif VIEW_MODE == 5
    fragColor = vec4(N * 0.5 + 0.5, 1.0);                         // no bent normals made: the normals
#else
    vec4 albedo = texelFetch(albedoMap, g, 0);
    float ao = occlusionAt(g, depth, nm);
    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 V = normalize(-P);
    float shininess = max(nm.w * 1000.0, 1.0);
#if MULTI_BOUNCE
    vec3 visibility = multiBounce(1.0 - ao, albedo.rgb);
#else
    vec3 visibility = vec3(1.0 - ao);
#endif
    vec3 color = ambient.rgb * ambient.a * albedo.rgb * visibility;
    vec3 direct = vec3(0.0);
    // A light that does not reach a point is masked with a select, not skipped with `continue`
    // or an `if` around its contribution: GL's pictures are bit for bit the same, and Mesa
    // 22.3's lavapipe does not crash. At a draw, lavapipe specialises a large shader on the
    // uniforms its branches test ("uniform inlining"); that branch in this loop, kept a loop
    // by two or more lights (one is unrolled away), makes it record one in its constant-buffer
    // slot 0, which its draw-time code then looks up as slot -1.
    for (int i = 0; i < LIGHT_COUNT; ++i) {
        vec3 toLight = lightPositionRange[i].xyz - P;
        float d = length(toLight);
        bool reached = d > 1e-6;   // a point at the light itself gets none of it
        vec3 L = toLight / (reached ? d : 1.0);
        float falloff = clamp(1.0 - d / max(lightPositionRange[i].w, 1e-6), 0.0, 1.0);
        falloff *= falloff;
        float nl = max(dot(N, L), 0.0);
        float spec = nl > 0.0 ? pow(max(dot(reflect(-L, N), V), 0.0), shininess) : 0.0;
        vec3 lit = lightColor[i].rgb * falloff * (albedo.rgb * nl + vec3(albedo.a) * spec);
        direct += mix(vec3(0.0), lit, bvec3(reached));
    }
#if AO_ON_ALL_LIGHT
    direct *= visibility;
#endif
    fragColor = vec4(color + direct, 1.0);
#endif
#endif
}
