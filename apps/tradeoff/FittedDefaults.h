#pragma once
// Each method's defaults are its fitted values. rtgi-tradeoff's fit writes what it found as
// fitted-defaults.json; the committed copy, docs/tradeoff/fitted-defaults.json, is what the
// code must hold, and tests/tradeoff fails while it does not, listing each change:
//
//     json fitted = fittedDefaultsJson(fits, "rtgi-tradeoff --out ...");
//     for (const std::string& change : codeChangesFor(fitted)) std::puts(change.c_str());
//
// Where the values live: a case's default strength is its SweepCase::strength (the kSweeps
// row of its module, engine/ao/techniques/); a fitted parameter's default is its
// ParameterSpec::defaultValue. A parameter several cases fit (HAAO's epsilon) has one
// default: the value of the first case, in registry order, that fits it; the others' values
// are reported, not enforced.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rtgi::tradeoff {

struct CaseFit {
    std::string key;                          // the technique case ("haao-near-square")
    float strength = 1;
    std::map<std::string, float> parameters;  // every parameter with a fit grid the case reads
};

// {"source": how it was made, "cases": {key: {"strength": s, "parameters": {name: v}}}}.
nlohmann::json fittedDefaultsJson(const std::vector<CaseFit>& fits, const std::string& source);

// The edits that make the code hold `fitted`, one line each naming where and what (empty:
// it holds them). A registry case missing from `fitted` is a line too (fit it).
std::vector<std::string> codeChangesFor(const nlohmann::json& fitted);

} // namespace rtgi::tradeoff
