#pragma once
// Deinterleaved sampling (Bavoil and Jansen, "Particle Shadows & Cache-Efficient
// Post-Processing", NVIDIA 2013) for SSAO: a 4x4 noise tile gives the 16 pixels of every
// 4x4 block 16 different sample patterns, so pixels shaded side by side fetch scattered
// texels. Split into 16 quarter-size layers, layer (i, j) holding the pixels (4x + i, 4y + j),
// every layer has one pattern and its fetches stay close together.
//
// A layered image is an atlas of 4 x 4 layers of layerSize = ceil(size / 4) each, layer
// (i, j) at (i, j) * layerSize. This class adds the two passes around the technique's own:
//
//     CDeinterleave split(device, resources, view);
//     FGResource layers = split.addDepthLayers(add, graph.depth, graph.width, graph.height);
//     ... the AO pass renders the AO buffer's atlas (atlasSize(aoWidth, aoHeight)) ...
//     FGResource ao = split.addReinterleave(add, aoLayers, graph.aoWidth, graph.aoHeight);
#include <cstdint>
#include <string_view>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

class CDeinterleave {
public:
    // The timed passes (a technique lists them with its own).
    static constexpr std::string_view kSplitPass = "ssao.deinterleave";
    static constexpr std::string_view kJoinPass = "ssao.reinterleave";

    // The atlas of 4 x 4 layers for an image of this size: 4 * ceil(size / 4).
    static std::uint32_t atlasSide(std::uint32_t side) { return 4 * ((side + 3) / 4); }

    // `view`: an AOView buffer whose gbufferSize is the G-buffer's and targetSize the AO
    // buffer's (TechniqueServices::view).
    CDeinterleave(render::CRenderDevice& device, const CResourceManager& resources, render::BufferHandle view);
    ~CDeinterleave();
    CDeinterleave(const CDeinterleave&) = delete;
    CDeinterleave& operator=(const CDeinterleave&) = delete;

    // Adds the pass that splits the G-buffer's linear depth (width x height) into its
    // layers (R32F); returns them.
    FGResource addDepthLayers(const AddPass& add, FGResource depth, std::uint32_t width, std::uint32_t height);
    // Adds the pass that puts an AO buffer of aoWidth x aoHeight back together from its
    // layers (R16F); returns it.
    FGResource addReinterleave(const AddPass& add, FGResource layers, std::uint32_t aoWidth, std::uint32_t aoHeight);

private:
    render::CRenderDevice& device_;
    render::ProgramHandle splitProgram_, joinProgram_;
    render::PipelineHandle splitPipeline_, joinPipeline_;
    render::BufferHandle view_;
};

} // namespace rtgi::ao
