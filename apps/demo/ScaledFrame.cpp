#include "ScaledFrame.h"

#include <algorithm>

#include "core/Error.h"
#include "core/Numbers.h"
#include "render/CShaderSource.h"
#include "slots.glsl"

namespace rtgi::demo {

ScaledFrame::ScaledFrame(render::CRenderDevice& device, const CResourceManager& resources, RenderScaleOptions options)
    : device_(device), resources_(resources), fixed_(std::clamp(options.scale, 0.0625f, 1.0f)) {
    if (options.targetFps > 0) dynamic_.emplace(DynamicResolutionOptions{.targetFps = options.targetFps, .startScale = fixed_});
}

ScaledFrame::~ScaledFrame() {
    frame_.reset();
    if (pipeline_) device_.destroyPipeline(pipeline_);
    if (program_) device_.destroyProgram(program_);
    if (sampler_) device_.destroySampler(sampler_);
}

ScaledFrame::Target ScaledFrame::target(const CViewport& window, render::TextureHandle windowColour,
                                        render::RenderTargetViewHandle windowTarget) {
    scaledThisFrame_ = scale() < 1.0f;
    if (!scaledThisFrame_) return {window, windowColour, windowTarget};
    const std::uint32_t w = std::max<std::uint32_t>(1, std::uint32_t(float(window.width) * scale() + 0.5f));
    const std::uint32_t h = std::max<std::uint32_t>(1, std::uint32_t(float(window.height) * scale() + 0.5f));
    if (!frame_) frame_ = std::make_unique<CFBO>(device_, FBODesc{.width = w, .height = h, .label = "frame.scaled"});
    frame_->resize(w, h);
    frame_->setCamera(window.camera);
    return {frame_->viewport(), frame_->colour(0), frame_->renderTarget(0)};
}

void ScaledFrame::upscale(render::CRenderContext& ctx, render::RenderTargetViewHandle windowTarget) {
    if (!scaledThisFrame_) return;
    if (!pipeline_) {
        render::ProgramDesc pd = render::loadProgramSources(resources_, "fullscreen.vert", "image.frag");
        pd.label = "demo.upscale";
        program_ = device_.createProgram(pd);
        if (!program_) throw Error("fullscreen.vert + image.frag", "shader program failed to build (see the log)");
        render::PipelineDesc d{.program = program_, .label = "demo.upscale"};
        d.raster.cull = render::CullMode::None;
        d.depth.test = render::Toggle::Off;
        d.depth.write = render::Toggle::Off;
        pipeline_ = device_.createPipeline(d);
        // Bilinear: the cheapest upscale that does not show the pixel grid.
        sampler_ = device_.createSampler({.minFilter = render::Filter::Linear, .magFilter = render::Filter::Linear,
                                          .addressU = render::AddressMode::ClampToEdge,
                                          .addressV = render::AddressMode::ClampToEdge, .label = "demo.upscale"});
        if (!pipeline_ || !sampler_) throw Error("render scale", "cannot create the upscale pipeline");
    }
    ctx.beginRenderPass({.colors = {{.view = windowTarget}}});
    ctx.setPipeline(pipeline_);
    ctx.setShaderResource(RTGI_TEX_IMAGE, frame_->shaderResource(0), sampler_);
    ctx.draw(3);
    ctx.endRenderPass();
    ctx.setShaderResource(RTGI_TEX_IMAGE, {});
}

bool ScaledFrame::frameTimed(double frameMs, double nowSeconds, bool hold) {
    if (!dynamic_ || hold) return false;
    return dynamic_->frameTimed(frameMs, nowSeconds);
}

std::string ScaledFrame::describe(const CViewport& window) const {
    const std::uint32_t w = frame_ && scale() < 1.0f ? frame_->width() : window.width;
    const std::uint32_t h = frame_ && scale() < 1.0f ? frame_->height() : window.height;
    std::string line = formatNumber("render scale %.3g: ", double(scale())) + std::to_string(w) + "x" + std::to_string(h);
    if (scale() < 1.0f) line += " upscaled to " + std::to_string(window.width) + "x" + std::to_string(window.height);
    line += dynamic_ ? formatNumber(", following %.3g fps", dynamic_->options().targetFps) : std::string(", fixed");
    return line;
}

} // namespace rtgi::demo
