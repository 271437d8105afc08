#include "ao/AOOverrides.h"

#include <charconv>
#include <cmath>

#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"
#include "scene/JsonReader.h"

namespace rtgi::ao {
namespace {

constexpr std::pair<const char*, DebugView> kViews[] = {{"final", DebugView::Final}, {"ao", DebugView::AOOnly},
                                                        {"normals", DebugView::Normals}, {"depth", DebugView::Depth},
                                                        {"albedo", DebugView::Albedo}, {"bent", DebugView::BentNormals}};

// The section's own keys, before the technique parameters'.
constexpr const char* kSharedKeys[] = {"method", "samples", "radius", "strength", "blur", "denoise", "temporal",
                                       "precision", "resolution", "aoOnAllLight", "multiBounce", "view"};

} // namespace

std::optional<DebugView> debugViewFromName(std::string_view name) {
    for (auto& [n, v] : kViews)
        if (name == n) return v;
    return std::nullopt;
}

std::vector<std::pair<std::string, DebugView>> debugViewNames() {
    std::vector<std::pair<std::string, DebugView>> names;
    for (auto& [n, v] : kViews) names.emplace_back(n, v);
    return names;
}

void AOOverrides::applyTo(AOSettings& s) const {
    if (method) {
        s.method = *method;
        if (!strength) s.strength = defaultSettings(*method).strength;   // its fitted strength
    }
    if (samples) s.samples = *samples;
    if (radius) s.radius = *radius;
    if (strength) s.strength = *strength;
    if (blur) s.blur = *blur;
    if (denoise) s.denoise = *denoise;
    if (temporal) s.temporal = *temporal;
    if (fp32) s.fp32 = *fp32;
    if (halfResolution) s.halfResolution = *halfResolution;
    if (aoOnAllLight) s.aoOnAllLight = *aoOnAllLight;
    if (multiBounce) s.multiBounce = *multiBounce;
    if (view) s.view = *view;
    for (const auto& [key, value] : parameters) s.set(key, value);
}

void AOOverrides::setParameter(const ParameterSpec& p, std::string_view text, const std::string& option) {
    if (p.kind == ParameterKind::Choice) {
        const int i = choiceIndex(p, text);
        if (i < 0) throw Error(option + ": expected " + choiceList(p, ", ", " or "));
        parameters[std::string(p.key)] = float(i);
        return;
    }
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size())
        throw Error(option + ": expected a number, got '" + std::string(text) + "'");
    if (const std::string why = parameterError(p, v); !why.empty()) throw Error(option + ": " + why);
    parameters[std::string(p.key)] = float(v);
}

AOOverrides readAOSection(const nlohmann::json& a, const std::filesystem::path& file, const std::string& ptr) {
    AOOverrides o;
    if (a.is_null()) return o;
    const JsonReader r(file);
    std::vector<std::string_view> keys(std::begin(kSharedKeys), std::end(kSharedKeys));
    const auto table = parameterTable();
    for (const ParameterSpec* p : table) {
        keys.push_back(p->key);
        if (!p->alias.empty()) keys.push_back(p->alias);
    }
    r.object(a, ptr, keys);
    if (a.contains("method")) {
        const auto names = methodNames();
        o.method = methodFromName(names[r.choiceIndex(a["method"], ptr + "/method", names)]);
    }
    if (a.contains("samples")) {
        int s = r.integer(a["samples"], ptr + "/samples");
        if (s < 1 || s > 256) r.fail(ptr + "/samples", "must be 1 to 256, got " + a["samples"].dump());
        o.samples = s;
    }
    if (a.contains("radius")) o.radius = r.numberIn(a["radius"], ptr + "/radius", 0, 1e9, true, "positive");
    if (a.contains("strength")) o.strength = r.numberIn(a["strength"], ptr + "/strength", 0, 1e3, false, ">= 0");
    if (a.contains("blur")) o.blur = r.boolean(a["blur"], ptr + "/blur");
    if (a.contains("denoise")) o.denoise = r.boolean(a["denoise"], ptr + "/denoise");
    if (a.contains("temporal")) o.temporal = r.boolean(a["temporal"], ptr + "/temporal");
    if (a.contains("aoOnAllLight")) o.aoOnAllLight = r.boolean(a["aoOnAllLight"], ptr + "/aoOnAllLight");
    if (a.contains("multiBounce")) o.multiBounce = r.boolean(a["multiBounce"], ptr + "/multiBounce");
    if (a.contains("precision")) o.fp32 = r.choice<bool>(a["precision"], ptr + "/precision", {{"fp16", false}, {"fp32", true}});
    if (a.contains("resolution"))
        o.halfResolution = r.choice<bool>(a["resolution"], ptr + "/resolution", {{"full", false}, {"half", true}});
    if (a.contains("view")) {
        std::vector<std::string_view> names;
        for (auto& [n, v] : kViews) names.push_back(n);
        o.view = kViews[r.choiceIndex(a["view"], ptr + "/view", names)].second;
    }
    for (const ParameterSpec* p : table)
        for (std::string_view key : {p->key, p->alias}) {
            if (key.empty() || !a.contains(key)) continue;
            const std::string at = ptr + "/" + std::string(key);
            const nlohmann::json& v = a[std::string(key)];
            float value = 0;
            if (p->kind == ParameterKind::Choice) {
                std::vector<std::string_view> names(p->choices.begin(), p->choices.begin() + p->choiceCount());
                value = float(r.choiceIndex(v, at, names));
            } else {
                const double d = p->kind == ParameterKind::Integer ? double(r.integer(v, at)) : r.number(v, at);
                if (const std::string why = parameterError(*p, d); !why.empty()) r.fail(at, why + ", got " + v.dump());
                value = float(d);
            }
            o.parameters[std::string(p->key)] = value;
        }
    return o;
}

} // namespace rtgi::ao
