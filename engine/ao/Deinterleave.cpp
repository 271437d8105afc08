#include "ao/Deinterleave.h"

#include <string>

#include "ao/FullscreenPass.h"

namespace rtgi::ao {
using namespace render;

CDeinterleave::CDeinterleave(CRenderDevice& device, const CResourceManager& resources, BufferHandle view)
    : device_(device), view_(view) {
    splitProgram_ = buildFullscreenProgram(device, resources, "deinterleave.frag");
    splitPipeline_ = device.createPipeline(fullscreenPipeline(splitProgram_, "deinterleave"));
    joinProgram_ = buildFullscreenProgram(device, resources, "reinterleave.frag");
    joinPipeline_ = device.createPipeline(fullscreenPipeline(joinProgram_, "reinterleave"));
}

CDeinterleave::~CDeinterleave() {
    device_.destroyPipeline(splitPipeline_);
    device_.destroyProgram(splitProgram_);
    device_.destroyPipeline(joinPipeline_);
    device_.destroyProgram(joinProgram_);
}

FGResource CDeinterleave::addDepthLayers(const AddPass& add, FGResource depth, std::uint32_t w, std::uint32_t h) {
    depth_ = depth;
    add(std::string(kSplitPass),
        [&, w, h](FGBuilder& b) {
            b.read(depth_);
            depthLayers_ = b.create({"ao.depthLayers", atlasSide(w), atlasSide(h), Format::R32F});
        },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_DEINTERLEAVE_SOURCE, c.srv(depth_));
            drawFullscreen(c, splitPipeline_, c.rtv(depthLayers_), view_);
            c.ctx.setShaderResource(RTGI_TEX_DEINTERLEAVE_SOURCE, {});
        });
    return depthLayers_;
}

FGResource CDeinterleave::addReinterleave(const AddPass& add, FGResource layers, std::uint32_t aw, std::uint32_t ah) {
    aoLayers_ = layers;
    add(std::string(kJoinPass),
        [&, aw, ah](FGBuilder& b) {
            b.read(aoLayers_);
            ao_ = b.create({"ao.raw", aw, ah, Format::R16F});
        },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_REINTERLEAVE_LAYERS, c.srv(aoLayers_));
            drawFullscreen(c, joinPipeline_, c.rtv(ao_), view_);
            c.ctx.setShaderResource(RTGI_TEX_REINTERLEAVE_LAYERS, {});
        });
    return ao_;
}

} // namespace rtgi::ao
