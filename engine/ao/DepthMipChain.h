#pragma once
// A chain of ever coarser copies of the G-buffer's linear depth, SAO-style (McGuire et al.
// 2012), so a technique that reads depth far from its pixel touches few texels. Level 0 is
// the G-buffer depth itself; level l is level l-1 halved (rounded down, at least 1), each
// texel the depth of one texel of the level below picked on a rotated grid,
// (2x + (y & 1), 2y + (x & 1)), not an average: a coarse texel holds one real surface point.
// depthLevelSourcePixel() in shaders/include/depthmip.glsl says which full-resolution pixel
// that is, so a technique reconstructs the point's exact position and a flat plane stays
// flat at every level.
//
// The frame graph has no mip levels, so each level is a resource of its own size and a
// shader reads each through its own sampler:
//
//     CDepthMipChain mips(device, resources, view);
//     auto levels = mips.addPasses(graph.addPass, graph.depth, graph.width, graph.height);
//     ... in the reading pass: mips.bind(c, levels, kSlots, pointSampler); draw; mips.unbind(c, kSlots);
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

class CDepthMipChain {
public:
    static constexpr int kMaxLevels = 5;   // level 0 (the G-buffer's) and four coarser
    // The timed passes that make levels 1.. (a technique lists them among its passes).
    static constexpr std::array<std::string_view, kMaxLevels - 1> kPasses = {"depth.mip1", "depth.mip2", "depth.mip3",
                                                                             "depth.mip4"};

    // `view`: any AOView buffer (the downsample reads none of it; drawFullscreen binds one).
    CDepthMipChain(render::CRenderDevice& device, const CResourceManager& resources, render::BufferHandle view);
    ~CDepthMipChain();
    CDepthMipChain(const CDepthMipChain&) = delete;
    CDepthMipChain& operator=(const CDepthMipChain&) = delete;

    // How many levels a width x height depth buffer gets (1 .. kMaxLevels; none below 1x1).
    static int levelCount(std::uint32_t width, std::uint32_t height);
    // Adds the passes that make levels 1..; returns every level, depth first.
    std::vector<FGResource> addPasses(const AddPass& add, FGResource depth, std::uint32_t width, std::uint32_t height);
    // Binds level i to slots[i] for a pass that reads them; a slot past the chain gets its
    // coarsest level, so every sampler the shader declares is bound.
    void bind(FGContext& c, std::span<const FGResource> levels, std::span<const std::uint32_t> slots,
              render::SamplerHandle sampler) const;
    static void unbind(FGContext& c, std::span<const std::uint32_t> slots);

private:
    render::CRenderDevice& device_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle view_;
    std::vector<FGResource> levels_;
};

} // namespace rtgi::ao
