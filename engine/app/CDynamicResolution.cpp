#include "app/CDynamicResolution.h"

#include <algorithm>
#include <cmath>

namespace rtgi {
namespace {

// A measurement at another scale this old says more about the machine then than now.
constexpr double kForgetSeconds = 8.0;

} // namespace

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

std::pair<std::uint32_t, std::uint32_t> CDynamicResolution::scaledSize(std::uint32_t width, std::uint32_t height, float scale) {
    auto side = [scale](std::uint32_t n) { return std::max<std::uint32_t>(1, std::uint32_t(std::lround(double(n) * double(scale)))); };
    return {side(width), side(height)};
}

float CDynamicResolution::CostModel::scaleFor(double ms) const {
    return float(std::sqrt(std::max(ms - fixedMs, 0.0) / perPixelMs));
}

// Least squares of time against scale^2 over the scales measured lately; a fit that says the
// pixels cost nothing, or that the fixed part is negative or nearly all of it, is not believed.
CDynamicResolution::CostModel CDynamicResolution::fit() const {
    auto squared = [this](int step) { return double(float(step) * options_.step) * double(float(step) * options_.step); };
    const double here = seen_.at(int(std::lround(scale_ / options_.step))).ms;
    const double s2 = double(scale_) * double(scale_);
    const CostModel pixelBound{0, here / s2};
    if (seen_.size() < 2) return pixelBound;
    double mx = 0, my = 0;
    for (const auto& [step, m] : seen_) mx += squared(step), my += m.ms;
    mx /= double(seen_.size()), my /= double(seen_.size());
    double sxy = 0, sxx = 0;
    for (const auto& [step, m] : seen_) sxy += (squared(step) - mx) * (m.ms - my), sxx += (squared(step) - mx) * (squared(step) - mx);
    const double perPixel = sxy / sxx;
    const double fixed = here - perPixel * s2;   // through this scale's own, latest measurement
    if (!(perPixel > 0) || fixed < 0 || fixed > 0.9 * here) return pixelBound;
    return {fixed, perPixel};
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
    if (!settling_ && (measured > 2.0 * targetMs || measured < 0.4 * targetMs)) {
        settleUntil_ = now + options_.settleSeconds;   // the work changed: what was measured is of the old one
        seen_.clear();
    }
    seen_[int(std::lround(scale_ / options_.step))] = {measured, now};
    std::erase_if(seen_, [&](const auto& entry) { return now - entry.second.at > kForgetSeconds; });
    const CostModel model = fit();
    settling_ = now < settleUntil_;
    if (settling_) {
        // Round down towards the cheaper side: a frame over the target is what the user feels.
        const float want = std::floor(model.scaleFor(options_.aim * targetMs) / options_.step + 1e-4f) * options_.step;
        return change(want, now);
    }
    if (now - lastChange_ < options_.holdSeconds) return false;
    if (measured > targetMs) return change(scale_ - options_.step, now);
    const float up = scale_ + options_.step;
    if (up <= options_.maxScale + 1e-6f && model.at(up) < options_.upHeadroom * targetMs) return change(up, now);
    return false;
}

} // namespace rtgi
