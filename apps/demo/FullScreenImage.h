#pragma once
// A texture drawn over the whole of a render target (fullscreen.vert + image.frag): the
// demo's reference and error pictures (nearest: one texel a pixel) and the upscale of a
// render-scaled frame (bilinear). The program, pipeline and sampler are made on the first
// draw and freed with the object (while the device lives).
//
//     FullScreenImage upscale(device, resources, render::Filter::Linear, "demo.upscale");
//     upscale.draw(ctx, windowTarget, scaledFrame.shaderResource(0));
#include <string>

#include "core/CResourceManager.h"
#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"

namespace rtgi::demo {

class FullScreenImage {
public:
    FullScreenImage(render::CRenderDevice& device, const CResourceManager& resources, render::Filter filter, std::string label);
    ~FullScreenImage();
    FullScreenImage(const FullScreenImage&) = delete;
    FullScreenImage& operator=(const FullScreenImage&) = delete;

    // Throws rtgi::Error when the program or pipeline cannot be made.
    void draw(render::CRenderContext& ctx, render::RenderTargetViewHandle target, render::ShaderResourceViewHandle image);

private:
    render::CRenderDevice& device_;
    const CResourceManager& resources_;
    render::Filter filter_;
    std::string label_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::SamplerHandle sampler_;
};

} // namespace rtgi::demo
