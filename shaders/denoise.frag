#version 450 core
#include "include/slots.glsl"
// One level of the edge-aware denoise of the AO buffer: an à-trous ("with holes") 3x3
// binomial kernel (1 2 1) whose taps lie `step` pixels apart, run at steps 1 and 2 so two
// passes cover a 7x7 footprint (more than the 4x4 noise tile of SSAO) at 18 taps. Each tap is weighted by the geometry of the
// G-buffer (a joint-bilateral filter), so occlusion stays on the surface it belongs to:
//  - plane distance: how far the tap's view-space point lies off the centre's tangent
//    plane, in units of the centre's pixel footprint, allowed to grow slowly (a quarter
//    per pixel) with the tap's distance for curved surfaces. A slanted floor keeps full
//    weight (its points lie in the plane); a far wall behind a pillar's edge lies tens of
//    footprints off the pillar's plane and gets none;
//  - normal agreement: pow(max(dot(N0, Nq), 0), 32), so a crease does not smear.
// What it cannot keep: where occlusion rises steeply towards a plane's own border (the
// dark line along a crease) the taps beyond the border get no weight, so the kernel is
// one-sided there and the peak comes out lower; the short reach keeps that small.
// Taps without a surface get no weight; a pixel without one keeps its value.
#include "include/aoparams.glsl"
#include "include/denoisetaps.glsl"

// C++ mirror: DenoiseConstants in engine/ao/CAODenoiser.cpp.
layout(std140, binding = RTGI_BLOCK_DENOISE) uniform Denoise {
    vec4 denoiseStep;             // x = tap spacing in AO pixels, y = plane tolerance in footprints
};

layout(binding = RTGI_TEX_DENOISE_INPUT) uniform sampler2D aoMap;
layout(binding = RTGI_TEX_DENOISE_DEPTH) uniform sampler2D depthMap;
layout(binding = RTGI_TEX_DENOISE_NORMAL) uniform sampler2D normalMap;

in vec2 uv;
out float occlusion;

void main() {
    occlusion = denoiseTaps(aoMap, depthMap, normalMap, ivec2(gl_FragCoord.xy), max(1, int(denoiseStep.x)), denoiseStep.y);
}
