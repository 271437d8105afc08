#pragma once
// The registry of AO techniques: TechniqueList.h's rows joined to their modules. Everything
// that lists methods or their parameters asks here — the command lines, scene files, the
// demo's F3 order, hot keys and overlay, rtgi-tradeoff's sweep, rtgi-bench's rows and the
// tests' method sweeps:
//
//     for (const TechniqueInfo& t : techniques()) std::puts(t.name.data());   // ssao, haao-near, ...
//     const ParameterSpec* p = findParameter("epsilon");
//     s.set(p->key, stepParameter(*p, s.parameter(p->key), true));
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "ao/AOSettings.h"
#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

struct TechniqueInfo {
    AOMethod method;
    std::string_view id;      // the enumerator's name: "HAAONear" (benchmark and test names)
    std::string_view name;    // "haao-near": --method, scene files
    std::string_view label;   // "HAAO near": tables, overlay
    std::string_view help;
    std::string_view moduleName;
    int variant;
    const TechniqueModule& module;
};

// Every technique in TechniqueList.h's order (AOMethod::None is not one).
std::span<const TechniqueInfo> techniques();
const TechniqueInfo* findTechnique(AOMethod method);          // nullptr for None
// Every distinct module, in the order its first row appears.
std::vector<const TechniqueModule*> techniqueModules();

// "none" and then every technique's name: what --method and scene files accept.
std::vector<std::string_view> methodNames();
// The same joined: "none, ssao, haao-near, haao-far, haao".
std::string methodNameList(std::string_view separator = ", ");

// Every technique parameter once, modules in order; its key is unique over all of them.
std::vector<const ParameterSpec*> parameterTable();
const ParameterSpec* findParameter(std::string_view keyOrAlias);
// The command-line spelling of a scene-file key: camelCase to kebab-case, "falloffRange"
// to "falloff-range" (without the leading "--"). One style for every program's options,
// the scene files keeping the JSON convention.
std::string optionName(std::string_view key);
// Why `value` is refused ("must be >= 0"), or empty when it is accepted.
std::string parameterError(const ParameterSpec& spec, double value);
// A choice's value from its name, or -1; "square or random" for messages.
int choiceIndex(const ParameterSpec& spec, std::string_view name);
std::string choiceList(const ParameterSpec& spec, std::string_view separator, std::string_view last);
// The overlay's text for a value: "%.3g" for numbers, whole for integers, the name for a choice.
std::string formatParameter(const ParameterSpec& spec, float value);
// A hot key press: ParameterSpec's up or down rule.
float stepParameter(const ParameterSpec& spec, float value, bool up);
// Whether a method reads the parameter (it is its module's and its variant's).
bool usesParameter(AOMethod method, const ParameterSpec& spec);

// The configurations the tests, rtgi-tradeoff and rtgi-bench sweep.
struct TechniqueCase {
    std::string name;                               // "HAAONearRandom"
    std::string key;                                // "haao-near-random"
    AOSettings settings;                            // method, the case's fixed parameter and default strength
    std::vector<int> tradeoffSamples;
    std::vector<const ParameterSpec*> fitted;       // parameters with a fit grid that the method reads
};
std::vector<TechniqueCase> techniqueCases();
// A method's defaults: the method, the default strength of its row's sweep case whose fixed
// parameter is at its default, else its first (SweepCase::strength, rtgi-tradeoff's fitted
// value; 1 for a row without a case), every
// parameter at its ParameterSpec default. What a command line or scene file that names a
// method but no strength should start from.
AOSettings defaultSettings(AOMethod method);
struct BenchmarkRow {
    std::string name;      // "SSAO32blur"
    AOSettings settings;
};
std::vector<BenchmarkRow> benchmarkRows();
// Whether a timed pass belongs to a technique (its AO cost), not to the G-buffer, blur or composite.
bool isTechniquePass(std::string_view pass);

} // namespace rtgi::ao
