#version 450 core
#include "include/slots.glsl"
// Benchmark-only: the texel-fetch floor of the SSAO pass (rtgi-bench, docs/benchmarks.md).
// It runs inside the frame, right after the SSAO pass (CAORenderer::setProbePass), on the
// same G-buffer, with the same defines (SAMPLES, ORTHO) and constants, and sets up every
// pixel and places every sample by the same code as ssao.frag
// (include/ssaosamples.glsl): it fetches the same depth, normal and noise texels and, for
// each sample, the same depth texel (SSAO fetches one for every sample, clamped onto the
// screen, and masks out those behind the camera or off the screen). What it leaves out is
// all of SSAO's occlusion math: which samples count, the depth comparison, the
// tangent-plane test and the falloff. The SSAO pass's time over this pass's is how far
// that math lifts the pass above its fetches and their addressing.
//
// It is a floor for this rasterizer's texel fetches (on llvmpipe: address arithmetic,
// bounds handling and a gather per SIMD lane), not a memory-bandwidth limit: the G-buffer
// of a 512x512 frame fits in the CPU's caches, and the cost is instructions, not bytes.
#include "include/aoparams.glsl"
#include "include/ssaoparams.glsl"
#include "include/ssaosamples.glsl"

in vec2 uv;
out float occlusion;

void main() {
    SSAOPixel p;
    if (!ssaoPixel(p)) { occlusion = 0.0; return; }   // SSAO skips the background too
    float acc = 0.0;
    for (int i = 0; i < SAMPLES; ++i) {
        SSAOSample s;
        ssaoSample(p, i, s);   // whether the sample counts is SSAO's math, not its fetch
        acc += ssaoFetch(p, i, s);
    }
    occlusion = acc * 1e-9;   // keeps every fetch live
}
