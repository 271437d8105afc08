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

CDepthMipChain::Layout CDepthMipChain::layout(std::uint32_t w, std::uint32_t h) {
    Layout out;
    out.width[0] = w, out.height[0] = h;
    while (out.levels < kMaxLevels && std::min(w, h) >= 2) {
        w = std::max(1u, w / 2), h = std::max(1u, h / 2);
        out.width[std::size_t(out.levels)] = w, out.height[std::size_t(out.levels)] = h;
        out.atlasWidth = std::max(out.atlasWidth, w);
        out.atlasHeight += h;
        ++out.levels;
    }
    return out;
}

FGResource CDepthMipChain::addPass(const AddPass& add, FGResource depth, std::uint32_t w, std::uint32_t h) {
    const Layout l = layout(w, h);
    if (l.levels == 1) return depth;
    return addTexturePass(add, std::string(kPass), depth, RTGI_TEX_DEPTH_MIP_SOURCE,
                          {"ao.depthChain", l.atlasWidth, l.atlasHeight, Format::RGBA32F}, pipeline_, view_);
}

} // namespace rtgi::ao
