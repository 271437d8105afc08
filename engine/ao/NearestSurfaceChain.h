#pragma once
// The bound that lets screen-space rays (ssrt, the hybrid's screen march) skip open space: per
// G-buffer pixel, the nearest depth its surface has for any sample landing in it
// (shaders/include/screensurface.glsl), and coarser levels each the least of level 0 over
// cells of 2^l x 2^l pixels, a hierarchical depth buffer of nearest surfaces.
//
// Why not the shared depth MIP chain (DepthMipChain.h): its texels hold one real surface
// point each, not the nearest, and a march skipping cells by it would miss the occluders it
// does not hold. This one is conservative, so the march answers exactly what testing every
// sample answers (tests/ao/ssrt_test.cpp holds the two equal).
//
// Level 0 (R32F, the G-buffer's size) is one pass over the normal and depth; levels 1 ..
// levels-1 lie in one R32F atlas made by a second pass, level l the G-buffer's size over 2^l
// rounded up, stacked from the bottom (screenrays.glsl finds the rows the same way). Made only
// by the techniques that march the screen, while they are selected.
//
//     CNearestSurfaceChain bound(device, resources, view);
//     const auto r = bound.addPasses(graph.addPass, graph.normal, graph.depth, graph.width, graph.height);
//     ... in the marching pass: b.read(r.level0), b.read(r.chain); bind them at RTGI_TEX_AO_NEAREST
//     and RTGI_TEX_AO_NEAREST_CHAIN; r.levels goes to the shader (its depthLevels)
#include <cstdint>
#include <string_view>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

class CNearestSurfaceChain {
public:
    static constexpr int kMaxLevels = 7;   // level 0 and six coarser: cells of up to 64 pixels
    static constexpr std::string_view kPass = "screen.bound";        // level 0 (a technique lists both)
    static constexpr std::string_view kChainPass = "screen.bound.chain";

    struct Layout {
        int levels = 1;                                // 1 .. kMaxLevels
        std::uint32_t atlasWidth = 0, atlasHeight = 0; // of levels 1..; 0 when levels == 1
    };
    static Layout layout(std::uint32_t width, std::uint32_t height);

    struct Resources {
        FGResource level0, chain;   // chain is level0 itself when levels == 1 (never read then)
        int levels = 1;
    };

    // `view`: an AOView buffer of this G-buffer's size (the passes read its gbufferSize).
    CNearestSurfaceChain(render::CRenderDevice& device, const CResourceManager& resources, render::BufferHandle view);
    ~CNearestSurfaceChain();
    CNearestSurfaceChain(const CNearestSurfaceChain&) = delete;
    CNearestSurfaceChain& operator=(const CNearestSurfaceChain&) = delete;

    Resources addPasses(const AddPass& add, FGResource normal, FGResource depth, std::uint32_t width,
                        std::uint32_t height);

private:
    render::CRenderDevice& device_;
    render::ProgramHandle level0Program_, chainProgram_;
    render::PipelineHandle level0Pipeline_, chainPipeline_;
    render::BufferHandle view_;
};

} // namespace rtgi::ao
