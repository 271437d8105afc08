#include "ScaledFrame.h"

#include <algorithm>

#include "core/Numbers.h"

namespace rtgi::demo {

ScaledFrame::ScaledFrame(render::CRenderDevice& device, const CResourceManager& resources, RenderScaleOptions options)
    : device_(device),
      fixed_(std::clamp(options.scale, 0.0625f, 1.0f)),
      upscale_(device, resources, render::Filter::Linear, "demo.upscale") {   // bilinear: the cheapest that hides the pixel grid
    if (options.targetFps > 0) dynamic_.emplace(DynamicResolutionOptions{.targetFps = options.targetFps, .startScale = fixed_});
}

ScaledFrame::Target ScaledFrame::target(const CViewport& window, render::TextureHandle windowColour,
                                        render::RenderTargetViewHandle windowTarget) {
    scaledThisFrame_ = scale() < 1.0f;
    if (!scaledThisFrame_) return {window, windowColour, windowTarget};
    const auto [w, h] = CDynamicResolution::scaledSize(window.width, window.height, scale());
    if (!frame_) frame_ = std::make_unique<CFBO>(device_, FBODesc{.width = w, .height = h, .label = "frame.scaled"});
    frame_->resize(w, h);
    frame_->setCamera(window.camera);
    return {frame_->viewport(), frame_->colour(0), frame_->renderTarget(0)};
}

void ScaledFrame::upscale(render::CRenderContext& ctx, render::RenderTargetViewHandle windowTarget) {
    if (!scaledThisFrame_) return;
    upscale_.draw(ctx, windowTarget, frame_->shaderResource(0));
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
