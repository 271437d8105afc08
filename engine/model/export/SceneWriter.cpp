#include "model/export/SceneWriter.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "model/export/JsonText.h"
#include "model/export/RawWriter.h"

namespace rtgi {
namespace {


// JSON readers (nlohmann) parse a number as a double and the scene parser narrows it to
// float: the float's shortest text could in principle round differently that way, so it
// is checked, and the double's shortest text (exact) written where it would.
std::string number(float f) {
    char b[64];
    char* e = std::to_chars(b, b + sizeof b, f).ptr;
    *e = '\0';
    if (float(std::strtod(b, nullptr)) != f) e = std::to_chars(b, b + sizeof b, double(f)).ptr;
    return std::string(b, e);
}

std::string vec(const glm::vec3& v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }

} // namespace

float verticalFovFromLens(float lensMm) {
    return float(2.0 * std::atan(12.0 / double(lensMm)) * 180.0 / 3.14159265358979323846);
}

std::string sceneJson(const C3DModel& m, const SceneJsonOptions& o) {
    // Model frame to world: Z-up models rotate -90 degrees about X.
    auto world = [&o](const glm::vec3& p) { return o.modelZUp ? glm::vec3(p.x, p.z, -p.y) : p; };
    std::string s = "{\n";
    s += "  \"comment\": " + jsonString("converted by rtgi-convert from " + m.sourceName) + ",\n";
    s += "  \"models\": [\n    {\"path\": " + jsonString(o.modelPath) + ", \"name\": " + jsonString(o.modelName);
    if (o.modelZUp) s += ", \"rotate\": [-90, 0, 0]";
    s += ", \"selectable\": false}\n  ]";
    if (!m.lights.empty()) {
        const Bounds b = m.bounds();
        float range = b.empty() ? 0.0f : glm::length(b.max - b.min);
        if (!(range > 0.0f) || !std::isfinite(range)) range = 50.0f;  // the scene format's default
        s += ",\n  \"lights\": [";
        for (std::size_t i = 0; i < m.lights.size(); ++i) {
            const Light& l = m.lights[i];
            glm::vec3 colour = glm::max(l.color, glm::vec3(0.0f));
            for (int k = 0; k < 3; ++k) if (!std::isfinite(colour[k])) colour[k] = 1.0f;
            s += i ? ",\n" : "\n";
            s += "    {\"type\": \"point\", \"name\": " + jsonString(l.name.empty() ? "light " + std::to_string(i) : l.name) +
                 ", \"colour\": " + vec(colour) + ", \"intensity\": 1, \"position\": " + vec(world(l.position)) +
                 ", \"range\": " + number(range) + "}";
        }
        s += "\n  ]";
    }
    for (const Camera& c : m.cameras) {
        if (c.position == c.target) continue;  // no direction: droppedBy lists it
        s += ",\n  \"camera\": {\"eye\": " + vec(world(c.position)) + ", \"target\": " + vec(world(c.target));
        if (c.lensMm > 0.0f && std::isfinite(c.lensMm)) {
            const float fov = verticalFovFromLens(c.lensMm);
            if (fov > 0.0f && fov < 180.0f) s += ", \"fov\": " + number(fov);
        }
        s += "}";
        break;
    }
    s += "\n}\n";
    return s;
}

void writeSceneJson(const C3DModel& m, const SceneJsonOptions& options, const std::filesystem::path& path) {
    RawWriter w(path);
    w.buf() = sceneJson(m, options);
    w.close();
}

} // namespace rtgi
