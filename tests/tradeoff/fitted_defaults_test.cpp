// Each method's defaults are its fitted values: the code holds what the committed
// docs/tradeoff/fitted-defaults.json says (rtgi-tradeoff's fit writes that file), and the
// check that says so notices a drifted strength, a drifted parameter and a missing case.
#include <gtest/gtest.h>

#include <fstream>

#include <nlohmann/json.hpp>

#include "FittedDefaults.h"
#include "TestPaths.h"
#include "ao/AOOverrides.h"
#include "ao/techniques/TechniqueRegistry.h"

namespace rtgi::tradeoff {
namespace {

nlohmann::json committed() {
    const std::filesystem::path file = rtgi::test::sourceDir() / "docs/tradeoff/fitted-defaults.json";
    std::ifstream in(file);
    EXPECT_TRUE(in.good()) << file;
    return nlohmann::json::parse(in);
}

std::string joined(const std::vector<std::string>& lines) {
    std::string s;
    for (const auto& l : lines) s += l + "\n";
    return s;
}

TEST(TradeoffFittedDefaults, CodeHoldsTheCommittedFit) {
    const std::vector<std::string> changes = codeChangesFor(committed());
    EXPECT_TRUE(changes.empty()) << "docs/tradeoff/fitted-defaults.json differs from the code; make these edits:\n" << joined(changes);
}

TEST(TradeoffFittedDefaults, EveryCaseIsInTheFile) {
    const nlohmann::json j = committed();
    for (const ao::TechniqueCase& c : ao::techniqueCases()) EXPECT_TRUE(j.at("cases").contains(c.key)) << c.key;
}

// A method's defaults carry the strength of its case with every parameter at its default,
// so a command line that names the method starts from the fitted strength.
TEST(TradeoffFittedDefaults, MethodDefaultsCarryTheirCaseStrength) {
    for (const ao::TechniqueCase& c : ao::techniqueCases()) {
        bool atDefaults = true;
        for (const auto& [key, value] : c.settings.parameters) atDefaults &= ao::findParameter(key)->defaultValue == value;
        if (!atDefaults) continue;
        const ao::AOSettings d = ao::defaultSettings(c.settings.method);
        EXPECT_EQ(d.method, c.settings.method) << c.key;
        EXPECT_EQ(d.strength, c.settings.strength) << c.key;
    }
    EXPECT_EQ(ao::defaultSettings(ao::AOMethod::None).strength, ao::AOSettings{}.strength);
}

// A scene file or command line that names a method and no strength gets the method's
// fitted strength; one that gives a strength keeps it.
TEST(TradeoffFittedDefaults, NamingAMethodStartsFromItsFittedStrength) {
    for (const ao::TechniqueInfo& t : ao::techniques()) {
        ao::AOSettings s;
        s.strength = 123.0f;
        ao::readAOSection({{"method", std::string(t.name)}}, "scene.json").applyTo(s);
        EXPECT_EQ(s.strength, ao::defaultSettings(t.method).strength) << t.name;
        ao::readAOSection({{"method", std::string(t.name)}, {"strength", 0.5}}, "scene.json").applyTo(s);
        EXPECT_EQ(s.strength, 0.5f) << t.name;
    }
}

TEST(TradeoffFittedDefaults, DriftIsNoticed) {
    const std::vector<ao::TechniqueCase> cases = ao::techniqueCases();
    ASSERT_FALSE(cases.empty());
    std::vector<CaseFit> fits;
    for (const ao::TechniqueCase& c : cases) {
        CaseFit f{c.key, c.settings.strength, {}};
        for (const ao::ParameterSpec* p : c.fitted) f.parameters[std::string(p->key)] = p->defaultValue;
        fits.push_back(f);
    }
    EXPECT_TRUE(codeChangesFor(fittedDefaultsJson(fits, "test")).empty());

    auto strength = fits;
    strength[0].strength *= 1.5f;
    const auto s = codeChangesFor(fittedDefaultsJson(strength, "test"));
    ASSERT_EQ(s.size(), 1u) << joined(s);
    EXPECT_NE(s[0].find(cases[0].key), std::string::npos) << s[0];
    EXPECT_NE(s[0].find(".strength"), std::string::npos) << s[0];

    for (std::size_t i = 0; i < fits.size(); ++i) {
        if (fits[i].parameters.empty()) continue;
        auto parameter = fits;
        auto& [key, value] = *parameter[i].parameters.begin();
        value = value * 2 + 1;
        const auto p = codeChangesFor(fittedDefaultsJson(parameter, "test"));
        // Only the first case that fits a parameter sets its default; a later one changes nothing.
        bool first = true;
        for (std::size_t j = 0; j < i; ++j) first &= !fits[j].parameters.count(key);
        if (first) {
            ASSERT_EQ(p.size(), 1u) << joined(p);
            EXPECT_NE(p[0].find(".defaultValue"), std::string::npos) << p[0];
            EXPECT_NE(p[0].find(key), std::string::npos) << p[0];
        } else {
            EXPECT_TRUE(p.empty()) << joined(p);
        }
    }

    auto missing = fits;
    missing.pop_back();
    const auto m = codeChangesFor(fittedDefaultsJson(missing, "test"));
    ASSERT_EQ(m.size(), 1u) << joined(m);
    EXPECT_NE(m[0].find(cases.back().key), std::string::npos) << m[0];
}

} // namespace
} // namespace rtgi::tradeoff
