#pragma once
// What a CAORenderer frame saw, turned into inputs of the ray-traced reference, and the
// reference AO of that frame (library rtgi_tradeoff; rtgi-tradeoff and the demo use it).
//
// The reference must see exactly what the GPU rendered:
//  - geometry: every entity the G-buffer draws (scene.collect and collectAnimated of
//    Pass::Geometry; MD2 entities at the pose of the scene's time), each vertex transformed
//    by camera.viewDouble() * world in double precision, then rounded to float: the same eye
//    space as the G-buffer pass;
//  - pixels: eye-space positions reconstructed from the G-buffer's linear depth exactly
//    as shaders/include/aoparams.glsl reconstructPosition does (pixel centres);
//  - normals: the *geometric* normal of the triangle seen through the pixel centre (a ray
//    cast into the reference scene), turned towards the camera. The G-buffer normal is
//    the interpolated shading normal; it is used only where the ray finds nothing (a
//    silhouette pixel the rasteriser covered and the ray just missed).
//
//     renderer.render(ctx, scene, camera, viewport, frame, t);   // any AO method
//     ViewReference v = computeViewReference(device, renderer, scene, camera, w, h,
//                                            {.radius = renderer.settings().radius});
//     // v.result.ao: reference occlusion, rows bottom first (as clip-space y), 0 on background
//     std::vector<float> gpu = readOcclusion(device, renderer, w, h);   // same layout
//     AoMetrics m = compareAO(gpu, v.result.ao, v.samples.covered, w, h);
//
// Costs: gathering and the BVH build take well under a second for Sponza; the reference
// itself takes seconds to minutes (ReferenceAO.h). Pass options.progress to cancel.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/ImageRows.h"
#include "ao/CAORenderer.h"
#include "reference/ReferenceAO.h"
#include "render/CRenderDevice.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"

namespace rtgi::tradeoff {

struct EyeGeometry {
    std::vector<float> xyz;            // 3 floats a vertex, eye space
    std::vector<std::uint32_t> indices;
};

// The triangles of every Pass::Geometry entity in eye space, MD2 entities included (call
// scene.update first).
EyeGeometry gatherEyeGeometry(const CBasicSceneManager& scene, const glm::dmat4& view);

struct SampleStats {
    std::size_t covered = 0;        // pixels with a surface in the G-buffer
    std::size_t rayNormals = 0;     // of those, normal from the ray-cast triangle
    std::size_t fallbackNormals = 0; // ray missed: G-buffer (shading) normal used
    std::size_t depthMismatch = 0;  // ray hit further than 1% from the G-buffer depth
};

// The GL half of gbufferSamples: the linear-depth and normal targets of the last frame
// `renderer` drew (CAORenderer::gbufferTextures()) and the camera's projection scales.
// Call it on the thread that owns the GL context; the rest runs on any thread.
struct GBufferReadback {
    int width = 0, height = 0;
    std::vector<float> depth;    // width*height linear depths, rows bottom first
    std::vector<float> normal;   // 4 floats a pixel
    glm::vec2 scale{1.0f};       // projection [0][0], [1][1]
    bool ortho = false;
};
GBufferReadback readGBuffer(render::CRenderDevice& device, const ao::CAORenderer& renderer, const CCamera& camera,
                            int width, int height);
// The CPU half: samples from a readback (no GL; any thread).
reference::GBufferSamples gbufferSamples(const GBufferReadback& readback, const reference::ReferenceScene& scene,
                                         SampleStats* stats = nullptr);

// G-buffer samples of the last frame `renderer` drew at width x height (rows bottom first).
// Reads the linear-depth and normal targets back (CAORenderer::gbufferTextures()).
reference::GBufferSamples gbufferSamples(render::CRenderDevice& device, const ao::CAORenderer& renderer,
                                         const CCamera& camera, int width, int height,
                                         const reference::ReferenceScene& scene, SampleStats* stats = nullptr);

// The final occlusion at width x height (rows bottom first) as the composite applied it:
// at half resolution the renderer's joint-bilateral upsample
// (CAORenderer::fullResolutionOcclusion). A buffer of another size (a frame of another
// size than the G-buffer) is resampled bilinearly at pixel centres, clamped at the border.
std::vector<float> readOcclusion(render::CRenderDevice& device, ao::CAORenderer& renderer, int width, int height);

struct ViewReference {
    EyeGeometry geometry;
    reference::GBufferSamples samples;
    reference::ReferenceResult result;
    SampleStats stats;
};

// All of the above for the last frame: geometry, samples, and computeReferenceAO with
// `options` (set radius to the renderer's; set cacheDir to reuse results).
ViewReference computeViewReference(render::CRenderDevice& device, const ao::CAORenderer& renderer,
                                   const CBasicSceneManager& scene, const CCamera& camera, int width, int height,
                                   const reference::ReferenceOptions& options);

// The same in two halves, for a caller that keeps rendering while the reference runs
// (the demo's F9): gatherViewReference reads back on the GL thread (call scene.update
// first); computeViewReference(inputs, ...) builds the BVH and integrates, no GL, on any
// thread (options.progress runs on that thread).
struct ViewReferenceInputs {
    EyeGeometry geometry;
    GBufferReadback gbuffer;
};
ViewReferenceInputs gatherViewReference(render::CRenderDevice& device, const ao::CAORenderer& renderer,
                                        const CBasicSceneManager& scene, const CCamera& camera, int width,
                                        int height);
ViewReference computeViewReference(ViewReferenceInputs inputs, const reference::ReferenceOptions& options);

// Rows top first (for image files and textures) from the reference's bottom-first rows:
// core/ImageRows.h.
using rtgi::flipRows;

} // namespace rtgi::tradeoff
