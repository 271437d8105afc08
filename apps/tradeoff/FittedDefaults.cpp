#include "FittedDefaults.h"

#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "ao/techniques/TechniqueRegistry.h"

namespace rtgi::tradeoff {
namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

bool same(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(b)); }

} // namespace

nlohmann::json fittedDefaultsJson(const std::vector<CaseFit>& fits, const std::string& source) {
    nlohmann::json cases = nlohmann::json::object();
    // Floats as the decimal a person would type (0.05, not 0.0500000007).
    const auto decimal = [](float v) { return std::stod(number(double(v))); };
    for (const CaseFit& f : fits) {
        nlohmann::json parameters = nlohmann::json::object();
        for (const auto& [key, value] : f.parameters) parameters[key] = decimal(value);
        cases[f.key] = {{"strength", decimal(f.strength)}, {"parameters", parameters}};
    }
    return {{"source", source}, {"cases", cases}};
}

std::vector<std::string> codeChangesFor(const nlohmann::json& fitted) {
    std::vector<std::string> out;
    const nlohmann::json& cases = fitted.at("cases");
    std::set<std::string> parameterDone;
    for (const ao::TechniqueCase& c : ao::techniqueCases()) {
        const ao::TechniqueInfo* t = ao::findTechnique(c.settings.method);
        const std::string module = t ? std::string(t->moduleName) : "?";
        if (!cases.contains(c.key)) {
            out.push_back(c.key + ": no fitted values (run rtgi-tradeoff's fit and commit its fitted-defaults.json)");
            continue;
        }
        const nlohmann::json& f = cases.at(c.key);
        const double strength = f.at("strength").get<double>();
        if (!same(c.settings.strength, strength))
            out.push_back("module " + module + ", kSweeps row .key = \"" + c.key + "\": .strength = " + number(strength) +
                          "f (the code has " + number(c.settings.strength) + ")");
        for (const ao::ParameterSpec* p : c.fitted) {
            const std::string key(p->key);
            if (!f.at("parameters").contains(key)) {
                out.push_back(c.key + ": no fitted " + key + " (run the fit)");
                continue;
            }
            if (!parameterDone.insert(key).second) continue;   // the first case that fits it sets its default
            const double v = f.at("parameters").at(key).get<double>();
            if (!same(p->defaultValue, v))
                out.push_back("module " + module + ", ParameterSpec .key = \"" + key + "\": .defaultValue = " + number(v) +
                              "f, and its help's \"(default ...)\" (the code has " + number(p->defaultValue) + "; fitted for " + c.key + ")");
        }
    }
    return out;
}

} // namespace rtgi::tradeoff
