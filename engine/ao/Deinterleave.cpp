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
    return addTexturePass(add, std::string(kSplitPass), depth, RTGI_TEX_DEINTERLEAVE_SOURCE,
                          {"ao.depthLayers", atlasSide(w), atlasSide(h), Format::R32F}, splitPipeline_, view_);
}

FGResource CDeinterleave::addReinterleave(const AddPass& add, FGResource layers, std::uint32_t aw, std::uint32_t ah) {
    return addTexturePass(add, std::string(kJoinPass), layers, RTGI_TEX_REINTERLEAVE_LAYERS,
                          {"ao.raw", aw, ah, Format::R16F}, joinPipeline_, view_);
}

} // namespace rtgi::ao
