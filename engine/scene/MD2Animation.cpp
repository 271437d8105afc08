#include "scene/MD2Animation.h"

#include <algorithm>
#include <cmath>

#include "core/Error.h"

namespace rtgi {

AnimationSample AnimationState::sample(double sceneTime) const {
    const auto first0 = std::uint32_t(std::max(0, first));
    if (count <= 1 || !(fps > 0.0f) || !std::isfinite(fps) || !std::isfinite(sceneTime)) return {first0, first0, 0.0f};
    const double n = double(count);
    double p = (sceneTime - startTime) * double(fps);
    if (!std::isfinite(p)) return {first0, first0, 0.0f};
    std::uint32_t i = 0, next = 0;
    double frac = 0.0;
    if (loop) {
        p = std::fmod(p, n);
        if (p < 0.0) p += n;
        // fmod of a tiny negative number plus n can round to n itself.
        double fl = std::floor(p);
        if (fl >= n) fl = 0.0, p = 0.0;
        i = std::uint32_t(fl);
        frac = p - fl;
        next = (i + 1) % std::uint32_t(count);
    } else {
        if (p <= 0.0) return {first0, first0, 0.0f};
        if (p >= n - 1.0) return {first0 + std::uint32_t(count - 1), first0 + std::uint32_t(count - 1), 0.0f};
        const double fl = std::floor(p);
        i = std::uint32_t(fl);
        frac = p - fl;
        next = i + 1;
    }
    // A blend that rounds to 1.0f in float is frame `next` itself; keep the sample in [0, 1).
    float blend = float(frac);
    if (blend >= 1.0f) blend = std::nextafter(1.0f, 0.0f);
    return {first0 + i, first0 + next, blend};
}

std::string animationNames(const std::vector<Animation>& animations) {
    std::string s;
    for (const auto& a : animations) s += (s.empty() ? "" : ", ") + a.name;
    return s.empty() ? "(none)" : s;
}

AnimationState playMd2Animation(const std::vector<Animation>& animations, std::string_view name,
                                const std::string& modelName, const AnimationOptions& options) {
    for (const auto& a : animations)
        if (a.name == name) {
            AnimationState s;
            s.name = a.name;
            s.first = a.first;
            s.count = std::max(1, a.count);
            s.loop = options.loop;
            s.fps = options.fps;
            s.startTime = options.startTime;
            return s;
        }
    throw Error(modelName, "no animation named '" + std::string(name) + "'; the model has: " + animationNames(animations));
}

} // namespace rtgi
