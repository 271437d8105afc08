#include "ao/DepthMipChain.h"

#include <algorithm>
#include <string>

#include "ao/FullscreenPass.h"

namespace rtgi::ao {
using namespace render;

CDepthMipChain::CDepthMipChain(CRenderDevice& device, const CResourceManager& resources, BufferHandle view)
    : device_(device), view_(view) {
    program_ = buildFullscreenProgram(device, resources, "depthmip.frag");
    pipeline_ = device.createPipeline(fullscreenPipeline(program_, "depthmip"));
}

CDepthMipChain::~CDepthMipChain() {
    device_.destroyPipeline(pipeline_);
    device_.destroyProgram(program_);
}

int CDepthMipChain::levelCount(std::uint32_t width, std::uint32_t height) {
    int n = 1;
    for (std::uint32_t side = std::min(width, height); side >= 2 && n < kMaxLevels; side /= 2) ++n;
    return n;
}

std::vector<FGResource> CDepthMipChain::addPasses(const AddPass& add, FGResource depth, std::uint32_t w, std::uint32_t h) {
    levels_.assign(1, depth);
    const int n = levelCount(w, h);
    for (int l = 1; l < n; ++l) {
        w = std::max(1u, w / 2), h = std::max(1u, h / 2);
        add(std::string(kPasses[std::size_t(l - 1)]),
            [&, l](FGBuilder& b) {
                b.read(levels_[std::size_t(l - 1)]);
                levels_.push_back(b.create({"ao.depth" + std::to_string(l), w, h, Format::R32F}));
            },
            [this, l](FGContext& c) {
                c.ctx.setShaderResource(RTGI_TEX_DEPTH_MIP_SOURCE, c.srv(levels_[std::size_t(l - 1)]), {});
                drawFullscreen(c, pipeline_, c.rtv(levels_[std::size_t(l)]), view_);
                c.ctx.setShaderResource(RTGI_TEX_DEPTH_MIP_SOURCE, {});
            });
    }
    return levels_;
}

void CDepthMipChain::bind(FGContext& c, std::span<const FGResource> levels, std::span<const std::uint32_t> slots,
                          SamplerHandle sampler) const {
    for (std::size_t i = 0; i < slots.size(); ++i)
        c.ctx.setShaderResource(slots[i], c.srv(levels[std::min(i, levels.size() - 1)]), sampler);
}

void CDepthMipChain::unbind(FGContext& c, std::span<const std::uint32_t> slots) {
    for (std::uint32_t s : slots) c.ctx.setShaderResource(s, {});
}

} // namespace rtgi::ao
