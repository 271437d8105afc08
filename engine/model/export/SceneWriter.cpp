#include "model/export/SceneWriter.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "model/export/RawWriter.h"

namespace rtgi {
namespace {

using Json = nlohmann::ordered_json;  // keys in the order written, as a person reads them

// The scene parser reads a number as a double (nlohmann) and narrows it to float. The
// double stored is the one the float's shortest text reads as, so the shortest text of
// that double (what nlohmann writes) is short and narrows back to the same float; in the
// rare case where that double would round to another float, the float's own value is stored.
double number(float f) {
    char b[64];
    *std::to_chars(b, b + sizeof b - 1, f).ptr = '\0';
    const double d = std::strtod(b, nullptr);
    return float(d) == f ? d : double(f);
}

Json vec(const glm::vec3& v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }

} // namespace

float verticalFovFromLens(float lensMm) {
    return float(2.0 * std::atan(12.0 / double(lensMm)) * 180.0 / 3.14159265358979323846);
}

std::string sceneJson(const C3DModel& m, const SceneJsonOptions& o) {
    // Model frame to world: Z-up models rotate -90 degrees about X.
    auto world = [&o](const glm::vec3& p) { return o.modelZUp ? glm::vec3(p.x, p.z, -p.y) : p; };
    Json scene;
    scene["comment"] = "converted by rtgi-convert from " + m.sourceName;
    Json model = {{"path", o.modelPath}, {"name", o.modelName}};
    if (o.modelZUp) model["rotate"] = {-90, 0, 0};
    model["selectable"] = false;
    scene["models"] = Json::array({model});
    if (!m.lights.empty()) {
        const Bounds b = m.bounds();
        float range = b.empty() ? 0.0f : glm::length(b.max - b.min);
        if (!(range > 0.0f) || !std::isfinite(range)) range = 50.0f;  // the scene format's default
        Json lights = Json::array();
        for (std::size_t i = 0; i < m.lights.size(); ++i) {
            const Light& l = m.lights[i];
            glm::vec3 colour = glm::max(l.color, glm::vec3(0.0f));
            for (int k = 0; k < 3; ++k) if (!std::isfinite(colour[k])) colour[k] = 1.0f;
            lights.push_back({{"type", "point"},
                              {"name", l.name.empty() ? "light " + std::to_string(i) : l.name},
                              {"colour", vec(colour)},
                              {"intensity", 1},
                              {"position", vec(world(l.position))},
                              {"range", number(range)}});
        }
        scene["lights"] = std::move(lights);
    }
    for (const Camera& c : m.cameras) {
        if (c.position == c.target) continue;  // no direction: droppedBy lists it
        Json camera = {{"eye", vec(world(c.position))}, {"target", vec(world(c.target))}};
        if (c.lensMm > 0.0f && std::isfinite(c.lensMm)) {
            const float fov = verticalFovFromLens(c.lensMm);
            if (fov > 0.0f && fov < 180.0f) camera["fov"] = number(fov);
        }
        scene["camera"] = std::move(camera);
        break;
    }
    // Names come from model files in any encoding: bytes that are not UTF-8 become U+FFFD.
    return scene.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

void writeSceneJson(const C3DModel& m, const SceneJsonOptions& options, const std::filesystem::path& path) {
    RawWriter w(path);
    w.buf() = sceneJson(m, options);
    w.close();
}

} // namespace rtgi
