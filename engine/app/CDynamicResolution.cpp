#include "app/CDynamicResolution.h"

#include <algorithm>
#include <cmath>

namespace rtgi {

CDynamicResolution::CDynamicResolution(DynamicResolutionOptions options) : options_(options) {
    options_.step = std::max(options_.step, 1e-3f);
    options_.minScale = std::clamp(options_.minScale, options_.step, 1.0f);
    options_.maxScale = std::clamp(options_.maxScale, options_.minScale, 1.0f);
    if (!(options_.targetFps > 0)) options_.targetFps = 30;
    scale_ = snap(options_.startScale);
}

float CDynamicResolution::snap(float s) const {
    const float steps = std::round(s / options_.step);
    return std::clamp(steps * options_.step, options_.minScale, options_.maxScale);
}

std::pair<std::uint32_t, std::uint32_t> CDynamicResolution::renderSize(std::uint32_t width, std::uint32_t height) const {
    auto side = [this](std::uint32_t n) { return std::max<std::uint32_t>(1, std::uint32_t(std::lround(double(n) * scale_))); };
    return {side(width), side(height)};
}

bool CDynamicResolution::change(float to, double now) {
    to = snap(to);
    if (std::abs(to - scale_) < options_.step * 0.5f) return false;
    scale_ = to;
    lastChange_ = now;
    skipNext_ = true;   // the next frame builds the new targets
    return true;
}

bool CDynamicResolution::frameTimed(double frameMs, double now) {
    if (start_ < 0) start_ = windowStart_ = now, settleUntil_ = now + options_.settleSeconds;
    if (!std::isfinite(frameMs) || frameMs <= 0) return false;
    if (skipNext_) {
        skipNext_ = false;
        window_.clear();
        windowStart_ = now;
        return false;
    }
    window_.push_back(frameMs);
    if (int(window_.size()) < options_.minFrames || now - windowStart_ < options_.decideSeconds) return false;

    std::vector<double> sorted = window_;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double measured = sorted[sorted.size() / 2];
    window_.clear();
    windowStart_ = now;

    const double targetMs = 1000.0 / options_.targetFps;
    // Pixel-bound: time ~ scale^2, so the scale that takes `ms` is scale * sqrt(ms / measured).
    auto scaleFor = [&](double ms) { return float(double(scale_) * std::sqrt(ms / measured)); };
    if (!settling_ && (measured > 2.0 * targetMs || measured < 0.4 * targetMs)) settleUntil_ = now + options_.settleSeconds;
    settling_ = now < settleUntil_;
    if (settling_) {
        // Round down towards the cheaper side: a frame over the target is what the user feels.
        const float want = std::floor(scaleFor(options_.aim * targetMs) / options_.step + 1e-4f) * options_.step;
        return change(want, now);
    }
    if (now - lastChange_ < options_.holdSeconds) return false;
    if (measured > targetMs) return change(scale_ - options_.step, now);
    const float up = scale_ + options_.step;
    const double predictedUp = measured * double(up / scale_) * double(up / scale_);
    if (up <= options_.maxScale + 1e-6f && predictedUp < options_.upHeadroom * targetMs) return change(up, now);
    return false;
}

} // namespace rtgi
