// The AO technique registry (engine/ao/techniques): every row's names are unique and
// round-trip, every parameter's default lies inside its range, its scene-file key parses
// (and its range is enforced there and on the command line), hot keys do not collide,
// and the sweep and benchmark rows name real methods and parameters. CPU only.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "ao/AOOverrides.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"

namespace rtgi::ao {
namespace {

// The section's value for `v`: a choice's name, or the number.
nlohmann::json jsonValue(const ParameterSpec& p, float v) {
    if (p.kind == ParameterKind::Choice) return std::string(p.choices[std::size_t(v)]);
    if (p.kind == ParameterKind::Integer) return int(v);
    return v;
}

std::string sectionError(const nlohmann::json& section) {
    try {
        readAOSection(section, "test.json");
    } catch (const Error& e) {
        return e.what();
    }
    return {};
}

TEST(TechniqueRegistry, NamesAreUniqueAndRoundTrip) {
    std::set<std::string_view> names{"none"}, ids, labels;
    ASSERT_FALSE(techniques().empty());
    for (const TechniqueInfo& t : techniques()) {
        EXPECT_TRUE(names.insert(t.name).second) << "method name twice: " << t.name;
        EXPECT_TRUE(ids.insert(t.id).second) << t.id;
        EXPECT_TRUE(labels.insert(t.label).second) << t.label;
        EXPECT_FALSE(t.help.empty()) << t.name;
        EXPECT_EQ(toString(t.method), t.name);
        EXPECT_EQ(methodFromName(t.name), t.method);
        EXPECT_EQ(findTechnique(t.method), &t);
        EXPECT_EQ(t.module.name, t.moduleName) << t.name << ": the module defines kModule_" << t.moduleName;
        EXPECT_NE(t.module.create, nullptr) << t.name;
    }
    EXPECT_EQ(methodFromName("none"), AOMethod::None);
    EXPECT_EQ(toString(AOMethod::None), "none");
    EXPECT_EQ(findTechnique(AOMethod::None), nullptr);
    EXPECT_EQ(methodFromName("hbao"), std::nullopt);
    EXPECT_EQ(methodNames().size(), techniques().size() + 1);
}

TEST(TechniqueRegistry, ParameterDefaultsLieInsideTheirRanges) {
    std::set<std::string_view> keys{"method", "samples", "radius", "strength", "blur", "denoise", "temporal", "precision", "resolution",
                                    "aoOnAllLight", "view"};
    std::set<Key> hotKeys;
    ASSERT_FALSE(parameterTable().empty());
    for (const ParameterSpec* p : parameterTable()) {
        SCOPED_TRACE(std::string(p->key));
        EXPECT_TRUE(keys.insert(p->key).second) << "scene-file key used twice";
        if (!p->alias.empty()) {
            EXPECT_TRUE(keys.insert(p->alias).second) << "alias used twice";
        }
        EXPECT_FALSE(p->help.empty());
        EXPECT_FALSE(p->rangeText.empty());
        EXPECT_EQ(findParameter(p->key), p);
        EXPECT_LE(p->lo, p->hi);
        EXPECT_GE(p->clampLo, p->lo);
        EXPECT_LE(p->clampLo, p->hi);
        if (p->kind == ParameterKind::Choice) {
            EXPECT_GE(p->choiceCount(), 2);
            EXPECT_GE(p->defaultValue, 0.0f);
            EXPECT_LT(p->defaultValue, float(p->choiceCount()));
        } else {
            EXPECT_EQ(parameterError(*p, p->defaultValue), "") << "default " << p->defaultValue;
            EXPECT_GE(p->defaultValue, p->clampLo) << "sanitised() would move the default";
            EXPECT_NE(parameterError(*p, double(p->hi) * 2 + 1), "") << "above the range is refused";
        }
        if (p->kind != ParameterKind::Number) {
            EXPECT_EQ(p->defaultValue, std::round(p->defaultValue));
        }
        for (float g : p->fitGrid) EXPECT_EQ(parameterError(*p, g), "") << "fit grid value " << g;
        for (float g : p->quickFitGrid) EXPECT_EQ(parameterError(*p, g), "") << "quick fit grid value " << g;
        for (Key k : {p->up, p->down})
            if (k != Key::Unknown) {
                EXPECT_TRUE(hotKeys.insert(k).second) << "hot key used twice";
            }
        EXPECT_EQ(AOSettings{}.parameter(p->key), p->defaultValue);
    }
}

TEST(TechniqueRegistry, SceneFileKeysParseAndEnforceTheirRanges) {
    for (const ParameterSpec* p : parameterTable()) {
        SCOPED_TRACE(std::string(p->key));
        const float value = p->kind == ParameterKind::Choice ? float(p->choiceCount() - 1)
                            : p->kind == ParameterKind::Integer ? p->hi
                                                                : p->hi / 2;
        for (std::string_view key : {p->key, p->alias}) {
            if (key.empty()) continue;
            AOSettings s;
            readAOSection({{std::string(key), jsonValue(*p, value)}}, "test.json").applyTo(s);
            EXPECT_EQ(s.parameter(p->key), value) << "through " << key;
        }
        const nlohmann::json bad = p->kind == ParameterKind::Choice ? nlohmann::json("no-such-choice")
                                                                    : nlohmann::json(double(p->hi) * 2 + 1);
        const std::string e = sectionError({{std::string(p->key), bad}});
        EXPECT_NE(e.find("test.json: /ao/" + std::string(p->key) + ": "), std::string::npos) << e;
        // The command line takes the same values and refuses the same.
        AOOverrides o;
        o.setParameter(*p, formatParameter(*p, value), "--" + std::string(p->key));
        EXPECT_FLOAT_EQ(o.parameters.at(std::string(p->key)), value);
        EXPECT_THROW(o.setParameter(*p, p->kind == ParameterKind::Choice ? "no-such-choice" : "1e30", "--x"), Error);
    }
    for (std::string_view name : methodNames()) {
        AOSettings s{.method = AOMethod::None};
        readAOSection({{"method", std::string(name)}}, "test.json").applyTo(s);
        EXPECT_EQ(toString(s.method), name);
    }
    EXPECT_NE(sectionError({{"method", "hbao"}}).find("expected one of: " + methodNameList()), std::string::npos);
}

TEST(TechniqueRegistry, SanitisingAndRebuildingFollowTheTable) {
    for (const ParameterSpec* p : parameterTable()) {
        SCOPED_TRACE(std::string(p->key));
        AOSettings s;
        s.set(p->key, NAN);
        EXPECT_EQ(s.sanitised().parameter(p->key), p->defaultValue) << "NaN becomes the default";
        s.set(p->key, -1e30f);
        EXPECT_EQ(s.sanitised().parameter(p->key), p->clampLo);
        AOSettings other;
        // Another value than the default: a choice's last, or its first where the last is the default.
        const float lastChoice = float(p->choiceCount() - 1);
        other.set(p->key, p->kind == ParameterKind::Choice ? (p->defaultValue == lastChoice ? 0.0f : lastChoice) : p->hi);
        EXPECT_EQ(AOSettings{}.needsRebuild(other), p->rebuilds);
    }
    EXPECT_THROW(AOSettings{}.parameter("no-such-parameter"), Error);
    EXPECT_THROW(AOSettings{}.set("no-such-parameter", 1), Error);
}

TEST(TechniqueRegistry, HotKeyStepsReturnToWhereTheyStarted) {
    for (const ParameterSpec* p : parameterTable()) {
        SCOPED_TRACE(std::string(p->key));
        if (p->kind == ParameterKind::Choice && p->up != Key::Unknown) {
            float v = p->defaultValue;
            for (int i = 0; i < p->choiceCount(); ++i) v = stepParameter(*p, v, true);
            EXPECT_EQ(v, p->defaultValue) << "a choice cycles through every value";
        } else if (p->up != Key::Unknown && p->down != Key::Unknown) {
            const float v = stepParameter(*p, stepParameter(*p, p->defaultValue, true), false);
            EXPECT_NEAR(v, p->defaultValue, 1e-6 * std::max(1.0f, p->defaultValue));
            EXPECT_GE(stepParameter(*p, p->clampLo, false), p->clampLo);
            EXPECT_LE(stepParameter(*p, p->hi, true), p->hi);
        }
    }
}

TEST(TechniqueRegistry, SweepAndBenchmarkRowsNameRealMethods) {
    std::set<std::string> names, keys;
    const auto cases = techniqueCases();
    ASSERT_FALSE(cases.empty());
    std::set<AOMethod> covered;
    for (const TechniqueCase& c : cases) {
        EXPECT_TRUE(names.insert(c.name).second) << c.name;
        EXPECT_TRUE(keys.insert(c.key).second) << c.key;
        EXPECT_NE(findTechnique(c.settings.method), nullptr) << c.name;
        EXPECT_FALSE(c.tradeoffSamples.empty()) << c.name;
        for (const auto& [key, value] : c.settings.parameters) {
            ASSERT_NE(findParameter(key), nullptr) << c.name << " fixes " << key;
            EXPECT_TRUE(usesParameter(c.settings.method, *findParameter(key))) << c.name << " fixes " << key;
        }
        for (const ParameterSpec* p : c.fitted) EXPECT_TRUE(usesParameter(c.settings.method, *p)) << c.name;
        covered.insert(c.settings.method);
    }
    for (const TechniqueInfo& t : techniques()) EXPECT_TRUE(covered.count(t.method)) << t.name << " has no sweep case";
    std::set<std::string> bench;
    for (const BenchmarkRow& r : benchmarkRows()) {
        EXPECT_TRUE(bench.insert(r.name).second) << r.name;
        EXPECT_NE(findTechnique(r.settings.method), nullptr) << r.name;
        for (const auto& [key, value] : r.settings.parameters)
            EXPECT_TRUE(findParameter(key) && usesParameter(r.settings.method, *findParameter(key))) << r.name << " fixes " << key;
    }
    for (const TechniqueModule* m : techniqueModules()) {
        EXPECT_FALSE(m->passes.empty()) << m->name;
        for (std::string_view pass : m->passes) EXPECT_TRUE(isTechniquePass(pass));
    }
    EXPECT_FALSE(isTechniquePass("gbuffer"));
    EXPECT_FALSE(isTechniquePass("composite"));
}

} // namespace
} // namespace rtgi::ao
