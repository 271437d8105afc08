#pragma once
// A chain of ever coarser copies of the G-buffer's linear depth, SAO-style (McGuire et al.
// 2012), so a technique that reads depth far from its pixel touches few texels. Level 0 is
// the G-buffer depth itself; level l is level l-1 halved (rounded down, at least 1), each
// texel the depth of one texel of the level below picked on a rotated grid,
// (2x + (y & 1), 2y + (x & 1)), not an average: a coarse texel holds one real surface point,
// and says which: its texels are (depth, x, y of the full-resolution pixel), so a technique
// reconstructs the point's exact position (a flat plane stays flat at every level).
//
// The frame graph has no mip levels, so levels 1.. lie in one RGBA32F atlas made by one
// pass (each texel follows the picks down to the G-buffer directly): level l is the
// rectangle of its size at (0, the sum of the heights of levels 1 .. l-1). A shader finds
// it the same way (horizon.frag's levelRow), and reads any level with one sampler.
//
//     CDepthMipChain mips(device, resources, view);
//     FGResource chain = mips.addPass(graph.addPass, graph.depth, graph.width, graph.height);
//     ... in the reading pass: b.read(chain) in setup; c.srv(chain) at its slot in execute
#include <array>
#include <cstdint>
#include <string_view>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

class CDepthMipChain {
public:
    static constexpr int kMaxLevels = 5;   // level 0 (the G-buffer's) and four coarser
    static constexpr std::string_view kPass = "depth.mip";   // the timed pass (a technique lists it)

    struct Layout {
        int levels = 1;                                           // 1 .. kMaxLevels
        std::array<std::uint32_t, kMaxLevels> width{}, height{};  // of each level
        std::uint32_t atlasWidth = 0, atlasHeight = 0;            // 0 when levels == 1
    };
    static Layout layout(std::uint32_t width, std::uint32_t height);

    // `view`: an AOView buffer of this G-buffer's size (the pass reads its gbufferSize).
    CDepthMipChain(render::CRenderDevice& device, const CResourceManager& resources, render::BufferHandle view);
    ~CDepthMipChain();
    CDepthMipChain(const CDepthMipChain&) = delete;
    CDepthMipChain& operator=(const CDepthMipChain&) = delete;

    // Adds the pass that makes the atlas of levels 1..; returns it, or `depth` itself when
    // the G-buffer is too small for a level 1 (a reader then never reads past level 0).
    FGResource addPass(const AddPass& add, FGResource depth, std::uint32_t width, std::uint32_t height);

private:
    render::CRenderDevice& device_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle view_;
};

} // namespace rtgi::ao
