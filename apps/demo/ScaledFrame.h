#pragma once
// The demo's render scale (--render-scale, --target-fps): the 3D frame renders into a target
// of scale × the window's size, is upscaled (bilinear) into the window's frame, and the
// overlay is drawn on top at full size. With a target frame rate the scale follows the
// measured frame time (CDynamicResolution); without, it stays where it was set. At scale 1
// the frame renders straight into the window's target, with no copy.
//
//     ScaledFrame scaled(device, resources, {.targetFps = 30});
//     each frame:  const ScaledFrame::Target t = scaled.target(windowViewport, frameColor(), frameRenderTarget());
//                  renderer.render(ctx, scene, camera, t.viewport, {t.colour, t.renderTarget}, time);
//                  scaled.upscale(ctx, frameRenderTarget());
//                  scaled.frameTimed(frameMs, secondsNow);   // may change the next frame's scale
#include <memory>
#include <optional>
#include <string>

#include "FullScreenImage.h"
#include "app/CDynamicResolution.h"
#include "core/CResourceManager.h"
#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"
#include "scene/CFBO.h"
#include "scene/CViewport.h"

namespace rtgi::demo {

struct RenderScaleOptions {
    float scale = 1;        // the fixed scale, or the dynamic one's start
    double targetFps = 0;   // > 0: the scale follows the frame time towards it
};

class ScaledFrame {
public:
    ScaledFrame(render::CRenderDevice& device, const CResourceManager& resources, RenderScaleOptions options);
    ScaledFrame(const ScaledFrame&) = delete;
    ScaledFrame& operator=(const ScaledFrame&) = delete;

    struct Target {
        CViewport viewport;                       // the scaled size, the window's camera
        render::TextureHandle colour;
        render::RenderTargetViewHandle renderTarget;
    };
    // Where this frame's 3D view renders: the window's own target at scale 1, else the
    // scaled one (made or resized here).
    Target target(const CViewport& window, render::TextureHandle windowColour, render::RenderTargetViewHandle windowTarget);
    // Draws the scaled frame over the whole window target; nothing at scale 1.
    void upscale(render::CRenderContext& ctx, render::RenderTargetViewHandle windowTarget);
    // The frame just finished took frameMs; `hold` keeps the scale (a reference AO of this
    // view is being computed or shown). True when the next frame's scale differs.
    bool frameTimed(double frameMs, double nowSeconds, bool hold);

    float scale() const { return dynamic_ ? dynamic_->scale() : fixed_; }
    bool dynamic() const { return dynamic_.has_value(); }
    bool settling() const { return dynamic_ && dynamic_->settling(); }
    // "render scale 0.5: 640x360 upscaled to 1280x720, following 30 fps"
    std::string describe(const CViewport& window) const;

private:
    render::CRenderDevice& device_;
    float fixed_ = 1;
    std::optional<CDynamicResolution> dynamic_;
    std::unique_ptr<CFBO> frame_;
    bool scaledThisFrame_ = false;
    FullScreenImage upscale_;
};

} // namespace rtgi::demo
