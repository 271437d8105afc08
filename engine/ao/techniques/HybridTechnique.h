#pragma once
// Hybrid rays (--method hybrid): rtao's rays, each marched through the depth buffer first as
// ssrt marches it and handed to the scene's BVH only where the screen cannot answer (the ray
// leaves the view, passes behind a depth sample by more than the thickness, or starts at a
// silhouette): shaders/hybrid.frag. CAORenderer::rayCounts() says how many of a frame's rays
// went to the BVH. Parameters: hybridThickness (in radii, fitted) and hybridSteps, as ssrt's
// rayThickness and maxSteps. Denoised and accumulated over frames by default; the renderer
// keeps the scene's BVH while it is selected (engine/ao/CSceneRays.h).
#include <cstdint>

#include "ao/AOSettings.h"
#include "ao/techniques/SSRTTechnique.h"

namespace rtgi::ao {

// hybrid.frag reads ssrt.frag's block (include/ssrtparams.glsl): the same march, its own
// thickness and step count.
using HybridConstants = SSRTConstants;

// The block for these settings (sanitised) and frame.
HybridConstants hybridConstants(const AOSettings& settings, std::uint64_t frameIndex);

} // namespace rtgi::ao
