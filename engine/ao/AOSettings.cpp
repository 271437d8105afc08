#include "ao/AOSettings.h"

#include <algorithm>
#include <cmath>

namespace rtgi::ao {
namespace {
float finiteOr(float v, float fallback) { return std::isfinite(v) ? v : fallback; }
} // namespace

AOSettings AOSettings::sanitised() const {
    AOSettings s = *this;
    s.samples = std::clamp(s.samples, 1, 256);
    s.radius = std::clamp(finiteOr(s.radius, 1.0f), 1e-6f, 1e7f);
    s.falloff = std::clamp(finiteOr(s.falloff, 1.0f), 0.0f, 1e6f);
    s.epsilon = std::clamp(finiteOr(s.epsilon, 0.05f), 1e-4f, 1.0f);
    s.strength = std::clamp(finiteOr(s.strength, 1.0f), 0.0f, 100.0f);
    s.bias = std::clamp(finiteOr(s.bias, 0.02f), 0.0f, 1.0f);
    s.coarseFactor = std::clamp(s.coarseFactor, 2, 16);
    return s;
}

bool AOSettings::needsRebuild(const AOSettings& o) const {
    return method != o.method || blur != o.blur || fp32 != o.fp32 || halfResolution != o.halfResolution ||
           coarseFactor != o.coarseFactor;
}

std::string_view toString(AOMethod m) {
    switch (m) {
    case AOMethod::None: return "none";
    case AOMethod::SSAO: return "ssao";
    case AOMethod::HAAONear: return "haao-near";
    case AOMethod::HAAOFar: return "haao-far";
    case AOMethod::HAAOCombined: return "haao";
    }
    return "?";
}

std::optional<AOMethod> methodFromName(std::string_view n) {
    if (n == "none") return AOMethod::None;
    if (n == "ssao") return AOMethod::SSAO;
    if (n == "haao" || n == "haao-combined") return AOMethod::HAAOCombined;
    if (n == "haao-near") return AOMethod::HAAONear;
    if (n == "haao-far") return AOMethod::HAAOFar;
    return std::nullopt;
}

} // namespace rtgi::ao
