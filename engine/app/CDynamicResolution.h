#pragma once
// Dynamic resolution, as real-time engines do it: the 3D frame renders at scale() times the
// window's size in each direction and is upscaled to it, and the scale follows the measured
// frame time towards a target frame rate. Without a GPU (llvmpipe renders on the CPU cores)
// this is what keeps a window interactive; headless runs and benchmarks keep the scale at 1
// so that every measured number stays comparable.
//
//     CDynamicResolution dr({.targetFps = 30});
//     each frame:  render the scene at dr.renderSize(windowW, windowH), upscale, draw the overlay;
//                  if (dr.frameTimed(frameMs, secondsNow)) the next frame's targets change size
//
// The rule, so the picture does not pump:
//  - the scale lies on a grid of `step` (1/16 by default) within [minScale, maxScale];
//  - the cost model is time = fixed + perPixel × scale², fitted to the last median measured
//    at each scale (before two scales are known, fixed = 0: all of it pixel-bound), so the
//    present, the overlay and the upscale, which do not shrink with the scale, are not
//    mistaken for pixels;
//  - while settling (the first settleSeconds, and again after the frame time left the
//    target by a factor of two: a new method, a new scene; the fit starts again then) it
//    jumps straight to the scale the model predicts;
//  - once settled it moves one step at a time, at least holdSeconds after the last change:
//    down when the frame is slower than the target, up only when the model says the next
//    step up would still leave headroom (upHeadroom of the target's time).
// Each decision reads the median of the frames since the last one (at least minFrames and
// decideSeconds of them); the first frame after a change, which pays for the new targets,
// is not counted.
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

namespace rtgi {

struct DynamicResolutionOptions {
    double targetFps = 30;        // > 0
    float minScale = 0.25f, maxScale = 1.0f;
    float step = 1.0f / 16.0f;
    float startScale = 1.0f;      // snapped to the grid
    double settleSeconds = 2.0;
    double holdSeconds = 1.0;
    double decideSeconds = 0.25;
    int minFrames = 3;
    double upHeadroom = 0.85;     // the predicted time one step up must be below this × target
    double aim = 0.92;            // while settling, aim at this × the target's time
};

class CDynamicResolution {
public:
    explicit CDynamicResolution(DynamicResolutionOptions options = {});

    float scale() const { return scale_; }
    const DynamicResolutionOptions& options() const { return options_; }
    // The render size at the current scale: each side rounded, at least one pixel.
    std::pair<std::uint32_t, std::uint32_t> renderSize(std::uint32_t width, std::uint32_t height) const {
        return scaledSize(width, height, scale_);
    }
    // The same for any scale (a fixed --render-scale has no controller).
    static std::pair<std::uint32_t, std::uint32_t> scaledSize(std::uint32_t width, std::uint32_t height, float scale);
    // One frame's measured time in ms at the current scale, and the wall time now in seconds
    // (any monotonic origin). True when the scale changed: the next frame renders at it.
    bool frameTimed(double frameMs, double nowSeconds);
    bool settling() const { return settling_; }

private:
    struct CostModel {
        double fixedMs = 0, perPixelMs = 0;   // time = fixedMs + perPixelMs * scale^2
        double at(float scale) const { return fixedMs + perPixelMs * double(scale) * double(scale); }
        float scaleFor(double ms) const;
    };
    float snap(float s) const;
    bool change(float to, double now);
    CostModel fit() const;

    DynamicResolutionOptions options_;
    float scale_ = 1;
    std::vector<double> window_;   // frame times since the last decision
    struct Seen {
        double ms = 0, at = 0;    // the median frame time measured, and when
    };
    std::map<int, Seen> seen_;     // grid step -> the last median measured there
    double start_ = -1, windowStart_ = 0, lastChange_ = -1e30, settleUntil_ = 0;
    bool settling_ = true, skipNext_ = false;
};

} // namespace rtgi
