#include "ao/AOSettings.h"

#include <algorithm>
#include <cmath>

#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"

namespace rtgi::ao {
namespace {
float finiteOr(float v, float fallback) { return std::isfinite(v) ? v : fallback; }

const ParameterSpec& spec(std::string_view key) {
    const ParameterSpec* p = findParameter(key);
    if (!p) throw Error("AO parameter '" + std::string(key) + "'", "no technique declares it (techniques/TechniqueRegistry.h)");
    return *p;
}
} // namespace

float AOSettings::parameter(std::string_view key) const {
    const ParameterSpec& p = spec(key);
    auto it = parameters.find(p.key);
    return it == parameters.end() ? p.defaultValue : it->second;
}

AOSettings& AOSettings::set(std::string_view key, float value) {
    parameters[std::string(spec(key).key)] = value;
    return *this;
}

AOSettings AOSettings::sanitised() const {
    AOSettings s = *this;
    s.samples = std::clamp(s.samples, 1, 256);
    s.radius = std::clamp(finiteOr(s.radius, 1.0f), 1e-6f, 1e7f);
    s.strength = std::clamp(finiteOr(s.strength, 1.0f), 0.0f, 100.0f);
    for (auto& [key, value] : s.parameters) {
        const ParameterSpec& p = spec(key);
        value = std::clamp(finiteOr(value, p.defaultValue), p.clampLo, p.hi);
        if (p.kind != ParameterKind::Number) value = std::round(value);
        if (p.kind == ParameterKind::Choice) value = std::min(value, float(p.choiceCount() - 1));
    }
    return s;
}

bool AOSettings::needsRebuild(const AOSettings& o) const {
    if (method != o.method || blur != o.blur || fp32 != o.fp32 || halfResolution != o.halfResolution ||
        denoiseOn() != o.denoiseOn() || temporalOn() != o.temporalOn())
        return true;
    for (const ParameterSpec* p : parameterTable())
        if (p->rebuilds && parameter(p->key) != o.parameter(p->key)) return true;
    return false;
}

bool AOSettings::denoiseOn() const {
    const TechniqueInfo* t = findTechnique(method);
    return t && denoise.value_or(t->module.denoisedByDefault);
}

bool AOSettings::temporalOn() const {
    const TechniqueInfo* t = findTechnique(method);
    return t && temporal.value_or(t->module.denoisedByDefault);
}

} // namespace rtgi::ao
