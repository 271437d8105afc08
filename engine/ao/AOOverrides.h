#pragma once
// AO settings given by a scene file's "ao" section or a command line: the fields given,
// applied over an application's own settings (the others keep its values).
//
//     const SceneDescription d = parseSceneFile("scenes/sponza.json");
//     ao::readAOSection(d.ao, d.file).applyTo(settings);   // throws naming file and key
//
// The section's keys are AOSettings' shared fields (method, samples, radius, strength,
// blur, denoise, temporal, precision, resolution, aoOnAllLight, multiBounce, view) and every
// technique parameter's key
// (techniques/TechniqueRegistry.h parameterTable()).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "ao/AOSettings.h"
#include "ao/techniques/ParameterSpec.h"

namespace rtgi::ao {

struct AOOverrides {
    std::optional<AOMethod> method;
    std::optional<int> samples;
    std::optional<float> radius, strength;
    std::optional<bool> blur, fp32, halfResolution, aoOnAllLight, multiBounce;
    std::optional<bool> denoise, temporal;   // given: replaces the method's default
    std::optional<DebugView> view;
    std::map<std::string, float, std::less<>> parameters;   // technique parameters by key
    void applyTo(AOSettings& settings) const;

    // A technique parameter from the command line's text: a number in its range, or one of
    // its choice names. Throws rtgi::Error "<option>: must be ..." otherwise.
    void setParameter(const ParameterSpec& spec, std::string_view text, const std::string& option);
};

// Reads a scene file's "ao" section (null: nothing given). Errors name `file` and the
// JSON pointer under `pointer`: "scene.json: /ao/method: unknown value 'hbao' (...)".
AOOverrides readAOSection(const nlohmann::json& section, const std::filesystem::path& file,
                          const std::string& pointer = "/ao");

// "none", "ssao", ... / "final", "ao", ...: the names --view and scene files use.
std::optional<DebugView> debugViewFromName(std::string_view name);
// Every debug view's name with its view, in menu order ("final" first): what --view offers.
std::vector<std::pair<std::string, DebugView>> debugViewNames();

} // namespace rtgi::ao
