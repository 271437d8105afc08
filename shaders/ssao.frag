#version 450 core
#include "include/slots.glsl"
// Screen-space ambient occlusion, thesis 3.1.4 (after Crytek, Mittring 2007):
//  recover the eye-space position P from depth; place sample points inside and on a
//  sphere of the AO radius around it; reflect each about a per-pixel random vector from a
//  4x4 noise texture (the "random reflection trick" against banding), and into the
//  normal's hemisphere; project to texture space; compare depths; a sample behind the
//  visible surface occludes with the quadratic falloff 1 / (1 + zd^2 k).
// Fixes to the thesis's listing, kept as the method's spirit:
//  - zd is measured in units of the radius, so k means the same at radius 1e-4 and 1e4;
//  - the surface found at a sample's pixel must rise above P's tangent plane: a plane
//    cannot occlude itself however steeply it is seen (the classic self-occlusion
//    artefact), and an unoccluded plane reads 0;
//  - samples that project behind the camera or off the screen count as unoccluded.
// The sample placement and those skips are include/ssaosamples.glsl, shared with the
// benchmarks' fetch floor. SAMPLES and ORTHO are compile-time (SSAOTechnique builds one
// program per pair): the loop unrolls and no sample branches on the camera's mode.
// DEINTERLEAVE 1 or 2 (engine/ao/Deinterleave.h): the target is the AO buffer as 16
// layers, texel q of layer l the AO pixel 4q + l, so the fragments one draw shades side by
// side share one reflection vector and fetch close together; the pixel and its samples
// are the interleaved pass's (1: read from the depth layers, 2: from the full depth).
#include "include/aoparams.glsl"
#include "include/ssaoparams.glsl"
#include "include/ssaosamples.glsl"

in vec2 uv;
out float occlusion;

void main() {
#if DEINTERLEAVE
    ivec2 aoSize = ivec2(targetSize.xy);
    ivec2 layerSize = (aoSize + 3) >> 2;
    ivec2 t = ivec2(gl_FragCoord.xy);
    ivec2 layer = t / layerSize;
    ivec2 a = 4 * (t - layer * layerSize) + layer;
    if (any(greaterThanEqual(a, aoSize))) { occlusion = 0.0; return; }   // past the edge (odd sizes)
    vec2 fragCoord = vec2(a) + 0.5;
#else
    vec2 fragCoord = gl_FragCoord.xy;
#endif
    SSAOPixel p;
    if (!ssaoPixel(fragCoord, p)) { occlusion = 0.0; return; }   // background, or NaN guard

    // The falloff 1 / (1 + (zd / radius)^2 k) with k / radius^2 taken once.
    float falloff = ssao.falloff / (ssao.radius * ssao.radius);
    // The tangent-plane test, dot(S - P, N) > bias for the surface point S at a sample's
    // texel, without rebuilding S: view positions are linear in the texel at a fixed depth,
    //   S - P = (sceneDepth - depth) * a(g) + sceneDepth * (texel - g) * step   (perspective)
    //   S - P = (texel - g) * step - (0, 0, sceneDepth - depth)                 (ortho)
    // with a(g) = P / depth and step = 2 / (size * (P00, P11)) in x and y. The difference
    // of depths is taken first, so a plane seen edge-on keeps its precision.
    vec2 stepN = 2.0 * gbufferSize.zw / projectionScale.xy * p.N.xy;
#if !ORTHO
    vec2 ndc = (vec2(p.g) + 0.5) * 2.0 * gbufferSize.zw - 1.0;
    float aN = dot(ndc / projectionScale.xy, p.N.xy) - p.N.z;
#endif
    float sum = 0.0;
    for (int i = 0; i < SAMPLES; ++i) {
        SSAOSample s;
        bool valid = ssaoSample(p, i, s);
        float sceneDepth = ssaoFetch(p, i, s);
        float zd = s.depth - sceneDepth;
        float dz = sceneDepth - p.depth;
        float along = dot(vec2(s.texel - p.g), stepN);
#if ORTHO
        float rise = along - dz * p.N.z;
#else
        float rise = dz * aN + sceneDepth * along;
#endif
        // Masked, not branched (include/ssaosamples.glsl says why).
        bool occludes = valid && sceneDepth > 0.0 && zd > 0.0 && rise > p.bias;
        sum += occludes ? 1.0 / (1.0 + zd * zd * falloff) : 0.0;
    }
    occlusion = clamp(sum * (ssao.strength / float(SAMPLES)), 0.0, 1.0);
}
