#pragma once
// The screen-space limit: the reference AO of what the G-buffer alone holds. The same
// rays as the reference (same pixels, origins, seeds and cosine-weighted directions,
// PixelRays.h; as many per pixel as the reference cast there, or the first maxRays of
// them), each of length `radius`,
// marched at pixel resolution against the depth buffer seen as a height field of
// thickness T. A ray is occluded when a sample along it lies behind the visible surface
// of the pixel it projects to by more than the depth bias and less than T. Nothing a
// screen-space method sees can do better, so
//
//     error(method vs reference) = error(limit vs reference)  [what no G-buffer holds]
//                                + error(method vs limit)     [the method's own]
//
// Usage, with the reference of the same G-buffer (ReferenceAO.h):
//
//     ScreenSpaceLimitOptions o;
//     o.radius = referenceOptions.radius;
//     o.thicknesses = {0.1f * o.radius, 0.4f * o.radius};   // plus T = infinity, always
//     o.raysPerPixel = reference.rays;                        // the reference's counts
//     ScreenSpaceLimit l = computeScreenSpaceLimit(gbuffer, {.scale = {p[0][0], p[1][1]}}, o);
//     // l.infinite[i]: occlusion with T = infinity; l.finite[k][i] with thicknesses[k]
//
// The surface a sample is compared with: the tangent plane of the pixel it projects to
// (that pixel's position and normal), cut by the eye ray through the sample; so a plane,
// however slanted, holds exactly and never occludes itself. Where that plane is nearly
// edge-on to the eye ray, or would put the surface at less than half the pixel's own depth,
// the pixel's own depth is used. The depth bias is biasPixels
// pixel footprints at that depth (half a pixel by default), which absorbs the float
// rounding of positions and the curvature within a pixel; against the pixel's own depth it
// is divided by the cosine between the pixel's normal and its eye ray, the depth range a
// slanted surface spans within one pixel.
//
// A sample outside the image ends its ray unoccluded (a straight line that leaves the
// image never comes back); a background pixel holds no occluder. The depth buffer is
// -position.z of each covered pixel (positions in eye space, the camera looking down -z).
//
// Threads and cache as the reference: pixels on parallelFor (results independent of the
// thread count), and with cacheDir set results are stored in <cacheDir>/ssl-<hex>.rtgissl,
// named after a hash of every input that decides them; a damaged file is ignored with a
// warning and recomputed.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "reference/Hash.h"
#include "reference/ReferenceAO.h"

namespace rtgi::reference {

// How eye space reaches pixels: ndc = scale * xy / -z (perspective) or scale * xy (ortho),
// pixel = (ndc * 0.5 + 0.5) * size, rows bottom first as GBufferSamples.
struct ScreenProjection {
    glm::vec2 scale{1.0f};   // the projection matrix's [0][0] and [1][1]
    bool ortho = false;
};

struct ScreenSpaceLimitOptions {
    float radius = 1.0f;                   // ray length, scene units (the reference's)
    std::vector<float> thicknesses;        // finite T > 0, scene units; T = infinity is always computed
    std::span<const std::uint16_t> raysPerPixel;   // the reference's counts (ReferenceResult::rays) ...
    int rays = 256;                        // ... or this many per covered pixel when raysPerPixel is empty
    int maxRays = 0;                       // > 0: at most the first maxRays of them (the cost is rays x pixels a ray)
    float biasPixels = 0.5f;               // depth bias in pixel footprints
    float originOffset = kDefaultOriginOffset;   // as ReferenceOptions: keep equal to the reference's
    std::uint64_t seed = 1;                      // as ReferenceOptions
    std::filesystem::path cacheDir;        // empty: no cache
};

struct ScreenSpaceLimit {
    int width = 0, height = 0;
    std::vector<float> infinite;                 // occlusion with T = infinity; 0 where not covered
    std::vector<std::vector<float>> finite;      // [k]: occlusion with options.thicknesses[k]
    bool fromCache = false;
    double seconds = 0.0;
    Hash128 key;
};

struct DeepScreen;

// Throws rtgi::Error on bad inputs (sizes, radius or a thickness not finite and > 0,
// raysPerPixel of the wrong size, a deep screen not of the image's size with its band).
// With `deep` (DeepScreen.h) the rays, still from the G-buffer's pixels, are marched against
// its layers, each a height field of the same thickness, and over its guard band: what a
// deeper screen could recover.
ScreenSpaceLimit computeScreenSpaceLimit(const GBufferSamples& gbuffer, const ScreenProjection& projection,
                                         const ScreenSpaceLimitOptions& options, const DeepScreen* deep = nullptr);

} // namespace rtgi::reference
