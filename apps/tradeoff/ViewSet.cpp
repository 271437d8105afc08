#include "ViewSet.h"

#include <nlohmann/json.hpp>

#include "JsonFile.h"
#include "core/Error.h"

namespace rtgi::tradeoff {

ViewSet loadViewSet(const std::filesystem::path& file) {
    const nlohmann::json j = readJsonFile(file, "the views file");
    ViewSet set;
    try {
        set.radiusFractions = j.at("radiusFractions").get<std::vector<float>>();
        set.splitReason = j.value("split", std::string());
        for (const auto& s : j.at("scenes")) {
            SceneDef d;
            d.name = s.at("name").get<std::string>();
            d.file = s.at("file").get<std::string>();
            d.fov = s.value("fovDegrees", 60.0f);
            d.rotateX = s.value("rotateXDegrees", 0.0f);
            for (const auto& v : s.at("views")) {
                const std::string where = d.name + " view " + std::to_string(d.views.size());
                const auto e = v.at("eye").get<std::vector<float>>(), t = v.at("target").get<std::vector<float>>();
                if (e.size() != 3 || t.size() != 3) throw Error(file.string(), where + ": eye and target need 3 numbers");
                const std::string use = v.at("use").get<std::string>();
                if (use != "fit" && use != "test") throw Error(file.string(), where + ": use must be \"fit\" or \"test\", not \"" + use + "\"");
                d.views.push_back({{e[0], e[1], e[2]}, {t[0], t[1], t[2]}, use == "fit"});
            }
            set.scenes.push_back(std::move(d));
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(file.string(), e.what());
    }
    if (set.radiusFractions.empty()) throw Error(file.string(), "radiusFractions is empty");
    return set;
}

} // namespace rtgi::tradeoff
