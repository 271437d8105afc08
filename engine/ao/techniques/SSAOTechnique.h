#pragma once
// SSAO (thesis 3.1.4): one pass, shaders/ssao.frag, sample points in a sphere of the AO
// radius compared against the depth buffer. Its parameters: falloff (the k of
// 1 / (1 + zd^2 k)), bias (offset along the normal, in radii) and depthMip (off by
// default: samples far from their pixel read a coarser level of a depth MIP chain,
// DepthMipChain.h, SAO's trick for keeping fetches close together) and deinterleave (off
// by default: the pass renders 16 layers of one noise vector each, Deinterleave.h; "layers"
// also reads the depth of the pixel's own layer, a grid 4 pixels coarser, "order" the full
// depth, so its picture is the interleaved pass's).
//
// The sample count and the camera's mode are compile-time constants of the shader (a loop
// llvmpipe unrolls, no per-sample branch on the projection): the technique builds the
// program for each (samples, ortho) pair the first time a frame asks for it and keeps it,
// picking one per frame, so neither a change of samples nor of camera rebuilds the graph.
#include <string>

#include <glm/glm.hpp>

#include "ao/AOSettings.h"

namespace rtgi::ao {

// C++ mirror of ssao.frag's SSAOParams block (std140).
struct SSAOConstants {
    float radius = 1.0f;     // scene units
    float falloff = 1.0f;
    float strength = 1.0f;
    float bias = 0.02f;      // in radii
    int samples = 16;
    // Texel offset into the 4x4 noise tile, x + 4 * y: 0 alone, and a new offset each
    // frame under temporal accumulation, so every pixel meets all 16 reflection vectors in
    // 16 frames.
    int noiseOffset = 0;
    int depthLevels = 1;       // of the depth MIP chain (depthMip on), else 1
    int pad = 0;
    glm::vec4 kernel[256]{};   // sample offsets in the unit ball (xyz), w = their length
};
static_assert(sizeof(SSAOConstants) == 32 + 256 * 16);

// The block as the SSAO pass fills it for these settings (shaders that read SSAO's
// constants, such as the benchmarks' fetch-bound pass, use it too).
SSAOConstants ssaoConstants(const AOSettings& settings);

// The defines ssao.frag (and every shader that includes include/ssaosamples.glsl) is
// built with: "#define SAMPLES 16\n#define ORTHO 0\n#define DEPTH_MIP 0\n". `samples` is
// clamped to 1..256; depthMip: far samples read the depth MIP chain (the depthMip parameter).
std::string ssaoDefines(int samples, bool ortho, bool depthMip = false);

} // namespace rtgi::ao
