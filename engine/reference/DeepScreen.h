#pragma once
// More of the scene than a G-buffer holds, to measure what a deeper screen could recover
// (computeScreenSpaceLimit's `deep` argument): a guard band, the image widened by a margin of
// pixels on every side, and a second depth layer, per pixel the nearest surface at least a
// minimum separation behind the first (the deep G-buffer of Mara, McGuire, Nowrouzezahrai and
// Luebke, HPG 2016). Cast here with Embree from the camera through each pixel's centre, both
// layers front faces only, as the G-buffer's rasterisation culls back faces.
//
//     DeepScreen deep = castDeepScreen(scene, gbuffer, projection, {.guardBand = 32, .secondLayer = true,
//                                                                    .minSeparation = 0.1f * radius});
//     ScreenSpaceLimit l = computeScreenSpaceLimit(gbuffer, projection, options, &deep);
//
// The image's own pixels keep the G-buffer's samples in the first layer, so a limit with a
// band of 0 and no second layer is the one-layer limit exactly.
#include <vector>

#include "reference/ReferenceAO.h"

namespace rtgi::reference {

struct ScreenProjection;

struct DeepScreenOptions {
    int guardBand = 0;          // pixels beyond each side of the image, 0 .. 4096
    bool secondLayer = false;
    float minSeparation = 0.0f; // depth from the first layer to the second, scene units, >= 0
};

struct DeepScreen {
    int guardBand = 0;
    GBufferSamples first;    // (width + 2 band) x (height + 2 band), rows bottom first
    GBufferSamples second;   // the same size, or empty without a second layer
};

// Throws rtgi::Error on bad options or an invalid G-buffer.
DeepScreen castDeepScreen(const ReferenceScene& scene, const GBufferSamples& image, const ScreenProjection& projection,
                          const DeepScreenOptions& options);

} // namespace rtgi::reference
