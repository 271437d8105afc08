#include "ao/NearestSurfaceChain.h"

#include <algorithm>
#include <array>
#include <memory>
#include <string>

#include "ao/FullscreenPass.h"

namespace rtgi::ao {
using namespace render;

CNearestSurfaceChain::CNearestSurfaceChain(CRenderDevice& device, const CResourceManager& resources, BufferHandle view)
    : device_(device), view_(view) {
    level0Program_ = buildFullscreenProgram(device, resources, "nearestsurface.frag");
    level0Pipeline_ = device.createPipeline(fullscreenPipeline(level0Program_, "screen.bound"));
    chainProgram_ = buildFullscreenProgram(device, resources, "nearestchain.frag");
    chainPipeline_ = device.createPipeline(fullscreenPipeline(chainProgram_, "screen.bound.chain"));
}

CNearestSurfaceChain::~CNearestSurfaceChain() {
    device_.destroyPipeline(chainPipeline_);
    device_.destroyProgram(chainProgram_);
    device_.destroyPipeline(level0Pipeline_);
    device_.destroyProgram(level0Program_);
}

CNearestSurfaceChain::Layout CNearestSurfaceChain::layout(std::uint32_t w, std::uint32_t h) {
    Layout out;
    // A level is worth having while the one below it has more than one texel across.
    while (out.levels < kMaxLevels && std::max(w, h) > 1) {
        w = (w + 1) / 2, h = (h + 1) / 2;
        out.atlasWidth = std::max(out.atlasWidth, w);
        out.atlasHeight += h;
        ++out.levels;
    }
    return out;
}

CNearestSurfaceChain::Resources CNearestSurfaceChain::addPasses(const AddPass& add, FGResource normal, FGResource depth,
                                                                std::uint32_t w, std::uint32_t h) {
    Resources r;
    // The pass's inputs and target, shared by its set-up (run inside add) and its execution.
    auto io = std::make_shared<std::array<FGResource, 3>>(std::array<FGResource, 3>{normal, depth, {}});
    add(
        std::string(kPass),
        [io, w, h](FGBuilder& b) {
            b.read((*io)[0]);
            b.read((*io)[1]);
            (*io)[2] = b.create({"ao.nearestSurface", w, h, Format::R32F});
        },
        [io, this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv((*io)[0]));
            c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv((*io)[1]));
            drawFullscreen(c, level0Pipeline_, c.rtv((*io)[2]), view_);
            c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, {});
            c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, {});
        });
    r.level0 = r.chain = (*io)[2];
    const Layout l = layout(w, h);
    r.levels = l.levels;
    if (l.levels > 1)
        r.chain = addTexturePass(add, std::string(kChainPass), r.level0, RTGI_TEX_NEAREST_SOURCE,
                                 {"ao.nearestSurfaceChain", l.atlasWidth, l.atlasHeight, Format::R32F}, chainPipeline_, view_);
    return r;
}

} // namespace rtgi::ao
