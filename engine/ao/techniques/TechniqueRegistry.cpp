#include "ao/techniques/TechniqueRegistry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/Error.h"

namespace rtgi::ao {

#define RTGI_AO_DECLARE_MODULE(id, name, label, module, variant, help) extern const TechniqueModule kModule_##module;
RTGI_AO_TECHNIQUES(RTGI_AO_DECLARE_MODULE)
#undef RTGI_AO_DECLARE_MODULE

namespace {

#define RTGI_AO_ROW(id, name, label, module, variant, help) \
    TechniqueInfo{AOMethod::id, #id, name, label, help, #module, variant, kModule_##module},
const TechniqueInfo kTechniques[] = {RTGI_AO_TECHNIQUES(RTGI_AO_ROW)};
#undef RTGI_AO_ROW

#define RTGI_AO_COUNT(...) +1
constexpr std::size_t kTechniqueCount = 0 RTGI_AO_TECHNIQUES(RTGI_AO_COUNT);
#undef RTGI_AO_COUNT
#define RTGI_AO_LAST(id, ...) AOMethod::id,
constexpr AOMethod kRowOrder[] = {RTGI_AO_TECHNIQUES(RTGI_AO_LAST)};
#undef RTGI_AO_LAST
// Row i is enumerator i + 1 (None is 0), so findTechnique indexes the table.
static_assert(std::size(kRowOrder) == kTechniqueCount);
static_assert([] {
    for (std::size_t i = 0; i < kTechniqueCount; ++i)
        if (std::size_t(kRowOrder[i]) != i + 1) return false;
    return true;
}());

} // namespace

std::span<const TechniqueInfo> techniques() { return kTechniques; }

const TechniqueInfo* findTechnique(AOMethod m) {
    const std::size_t i = std::size_t(m);
    return i >= 1 && i <= kTechniqueCount ? &kTechniques[i - 1] : nullptr;
}

std::vector<const TechniqueModule*> techniqueModules() {
    std::vector<const TechniqueModule*> out;
    for (const TechniqueInfo& t : kTechniques)
        if (std::find(out.begin(), out.end(), &t.module) == out.end()) out.push_back(&t.module);
    return out;
}

std::vector<std::string_view> methodNames() {
    std::vector<std::string_view> out{"none"};
    for (const TechniqueInfo& t : kTechniques) out.push_back(t.name);
    return out;
}

std::string methodNameList(std::string_view separator) {
    std::string out;
    for (std::string_view n : methodNames()) out += (out.empty() ? "" : std::string(separator)) + std::string(n);
    return out;
}

std::string_view toString(AOMethod m) {
    if (m == AOMethod::None) return "none";
    const TechniqueInfo* t = findTechnique(m);
    return t ? t->name : "?";
}

std::optional<AOMethod> methodFromName(std::string_view n) {
    if (n == "none") return AOMethod::None;
    for (const TechniqueInfo& t : kTechniques) {
        if (t.name == n) return t.method;
        // A sweep case that fixes nothing is another name of its row ("haao-combined").
        for (const SweepCase& c : t.module.sweeps)
            if (c.variant == t.variant && c.setKey.empty() && c.key == n) return t.method;
    }
    return std::nullopt;
}

std::vector<const ParameterSpec*> parameterTable() {
    std::vector<const ParameterSpec*> out;
    for (const TechniqueModule* m : techniqueModules())
        for (const ParameterSpec& p : m->parameters) out.push_back(&p);
    return out;
}

const ParameterSpec* findParameter(std::string_view key) {
    for (const ParameterSpec* p : parameterTable())
        if (p->key == key || (!p->alias.empty() && p->alias == key)) return p;
    return nullptr;
}

std::string optionName(std::string_view key) {
    std::string out;
    for (const char c : key) {
        if (c >= 'A' && c <= 'Z') {
            if (!out.empty()) out += '-';
            out += char(c - 'A' + 'a');
        } else {
            out += c;
        }
    }
    return out;
}

std::string parameterError(const ParameterSpec& p, double v) {
    bool ok = std::isfinite(v) && v <= double(p.hi) && (p.loOpen ? v > double(p.lo) : v >= double(p.lo));
    if (ok && p.kind != ParameterKind::Number) ok = v == std::floor(v);
    return ok ? std::string() : "must be " + std::string(p.rangeText);
}

int choiceIndex(const ParameterSpec& p, std::string_view name) {
    for (int i = 0; i < p.choiceCount(); ++i)
        if (p.choices[std::size_t(i)] == name) return i;
    return -1;
}

std::string choiceList(const ParameterSpec& p, std::string_view separator, std::string_view last) {
    std::string out;
    const int n = p.choiceCount();
    for (int i = 0; i < n; ++i)
        out += std::string(i == 0 ? "" : i == n - 1 ? last : separator) + std::string(p.choices[std::size_t(i)]);
    return out;
}

std::string formatParameter(const ParameterSpec& p, float v) {
    if (p.kind == ParameterKind::Choice) {
        const int i = std::clamp(int(v), 0, std::max(0, p.choiceCount() - 1));
        return std::string(p.choices[std::size_t(i)]);
    }
    char text[32];
    // An integer as a whole number: "%.3g" would turn 1024 into 1.02e+03, another value.
    if (p.kind == ParameterKind::Integer) std::snprintf(text, sizeof text, "%.0f", double(v));
    else std::snprintf(text, sizeof text, "%.3g", double(v));
    return text;
}

float stepParameter(const ParameterSpec& p, float v, bool up) {
    if (p.kind == ParameterKind::Choice) return float((int(v) + 1) % std::max(1, p.choiceCount()));
    if (up) return std::min(p.hi, v > 0 ? v * p.step : p.fromZero);
    return v < p.snapBelow ? p.clampLo : std::max(p.clampLo, v / p.step);
}

bool usesParameter(AOMethod m, const ParameterSpec& spec) {
    const TechniqueInfo* t = findTechnique(m);
    if (!t || !spec.readBy(t->variant)) return false;
    return std::any_of(t->module.parameters.begin(), t->module.parameters.end(),
                       [&](const ParameterSpec& p) { return &p == &spec; });
}

std::vector<TechniqueCase> techniqueCases() {
    std::vector<TechniqueCase> out;
    for (const TechniqueModule* m : techniqueModules())
        for (const SweepCase& c : m->sweeps) {
            const auto row = std::find_if(std::begin(kTechniques), std::end(kTechniques),
                                          [&](const TechniqueInfo& t) { return &t.module == m && t.variant == c.variant; });
            if (row == std::end(kTechniques)) throw Error("technique module " + std::string(m->name), "a sweep case names no row");
            TechniqueCase tc{std::string(c.name), std::string(c.key), AOSettings{.method = row->method}, {}, {}};
            tc.settings.strength = c.strength;
            if (!c.setKey.empty()) tc.settings.set(c.setKey, c.setValue);
            for (int n : c.tradeoffSamples)
                if (n > 0) tc.tradeoffSamples.push_back(n);
            for (const ParameterSpec& p : m->parameters)
                if (!p.fitGrid.empty() && p.readBy(c.variant)) tc.fitted.push_back(&p);
            out.push_back(std::move(tc));
        }
    return out;
}

AOSettings defaultSettings(AOMethod method) {
    AOSettings s{.method = method};
    const TechniqueInfo* t = findTechnique(method);
    if (!t) return s;
    // The row's case whose fixed parameter is at its default (HAAO near's square
    // neighbourhood), else its first case.
    const auto atDefault = [](const SweepCase& c) {
        const ParameterSpec* fixed = c.setKey.empty() ? nullptr : findParameter(c.setKey);
        return !fixed || fixed->defaultValue == c.setValue;
    };
    const SweepCase* chosen = nullptr;
    for (const SweepCase& c : t->module.sweeps)
        if (c.variant == t->variant && (!chosen || (!atDefault(*chosen) && atDefault(c)))) chosen = &c;
    if (chosen) s.strength = chosen->strength;
    return s;
}

std::vector<BenchmarkRow> benchmarkRows() {
    std::vector<BenchmarkRow> out;
    for (const TechniqueInfo& t : kTechniques)
        for (const BenchmarkCase& b : t.module.benchmarks)
            if (b.variant == t.variant) {
                AOSettings s{.method = t.method, .samples = b.samples, .blur = b.blur};
                if (!b.setKey.empty()) s.parameters[std::string(b.setKey)] = b.setValue;
                out.push_back({std::string(b.name), s});
            }
    return out;
}

bool isTechniquePass(std::string_view pass) {
    for (const TechniqueModule* m : techniqueModules())
        for (std::string_view p : m->passes)
            if (p == pass) return true;
    return false;
}

} // namespace rtgi::ao
