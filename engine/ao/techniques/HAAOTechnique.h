#pragma once
// HAAO (thesis 3.1.5, after Shanmugam & Arikan 2007): every ND-buffer pixel a sphere that
// occludes by the cap it subtends. Three rows share this module, by variant (the shader's
// mode): near (0) gathers full-resolution pixels within the AO radius, far (1) gathers a
// coarse buffer (its own pass, haao.coarse) out to where a sphere occludes less than
// epsilon, combined (2) adds both. Parameters: epsilon, coarseFactor, neighbourhood.

namespace rtgi::ao {

// C++ mirror of haao.frag's and downsample.frag's HAAOParams block (std140).
struct HAAOConstants {
    float radius = 1.0f;          // r_far, scene units
    float strength = 1.0f;
    float epsilon = 0.05f;        // far: smallest occlusion that counts
    float coarseFactor = 4.0f;    // far: block size of the coarse buffer, in pixels
    float maxFarPixels = 64.0f;   // far: gather window cap, in coarse pixels
    int samples = 16;
    int neighbourhood = 0;        // near: 0 square window, 1 random pixels
    int mode = 0;                 // 0 near, 1 far, 2 both
};
static_assert(sizeof(HAAOConstants) == 32);

} // namespace rtgi::ao
