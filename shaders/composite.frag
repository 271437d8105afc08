#version 450 core
#include "include/slots.glsl"
// Phong composite in view space (thesis: Color * (1 - Occlusion)). Ambient light is
// attenuated by the AO; with the "AO on all light" option the direct light is too.
// Lights arrive in view space, computed on the CPU in double precision.
#include "include/aoparams.glsl"

#define MAX_LIGHTS 8
layout(std140, binding = RTGI_BLOCK_COMPOSITE) uniform Composite {
    vec4 lightPositionRange[MAX_LIGHTS];  // view xyz, w = range
    vec4 lightColor[MAX_LIGHTS];          // rgb * intensity
    ivec4 lightCount;                     // x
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

void main() {
    ivec2 g = ivec2(gl_FragCoord.xy);
    float depth = texelFetch(depthMap, g, 0).r;
    float ao = flags.x != 0 ? clamp(texture(aoMap, uv).r, 0.0, 1.0) : 0.0;
    int view = flags.z;
    if (view == 1) { fragColor = vec4(vec3(1.0 - ao), 1.0); return; }              // AO only (visibility)
    if (!(depth > 0.0)) { fragColor = background; return; }
    vec4 nm = texelFetch(normalMap, g, 0);
    vec3 N = dot(nm.xyz, nm.xyz) > 1e-12 ? normalize(nm.xyz) : vec3(0.0, 0.0, 1.0);
    if (view == 2) { fragColor = vec4(N * 0.5 + 0.5, 1.0); return; }               // normals
    if (view == 3) { fragColor = vec4(vec3(1.0 / (1.0 + depth * 0.05)), 1.0); return; }  // depth
    vec4 albedo = texelFetch(albedoMap, g, 0);
    if (view == 4) { fragColor = vec4(albedo.rgb, 1.0); return; }                  // albedo

    vec3 P = reconstructPosition((vec2(g) + 0.5) * gbufferSize.zw, depth);
    vec3 V = normalize(-P);
    float shininess = max(nm.w * 1000.0, 1.0);
    vec3 visibility = flags.w != 0 ? multiBounce(1.0 - ao, albedo.rgb) : vec3(1.0 - ao);
    vec3 color = ambient.rgb * ambient.a * albedo.rgb * visibility;
    vec3 direct = vec3(0.0);
    for (int i = 0; i < lightCount.x && i < MAX_LIGHTS; ++i) {
        vec3 toLight = lightPositionRange[i].xyz - P;
        float d = length(toLight);
        if (d <= 1e-6) continue;
        vec3 L = toLight / d;
        float falloff = clamp(1.0 - d / max(lightPositionRange[i].w, 1e-6), 0.0, 1.0);
        falloff *= falloff;
        float nl = max(dot(N, L), 0.0);
        float spec = nl > 0.0 ? pow(max(dot(reflect(-L, N), V), 0.0), shininess) : 0.0;
        direct += lightColor[i].rgb * falloff * (albedo.rgb * nl + vec3(albedo.a) * spec);
    }
    if (flags.y != 0) direct *= visibility;
    fragColor = vec4(color + direct, 1.0);
}
