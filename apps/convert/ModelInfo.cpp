#include "ModelInfo.h"

#include <cstdio>

#include <nlohmann/json.hpp>

namespace rtgi::convert {

namespace {

std::string vec(const glm::vec3& v) {
    char b[96];
    std::snprintf(b, sizeof b, "[%.9g, %.9g, %.9g]", double(v.x), double(v.y), double(v.z));
    return b;
}

Bounds boundsOrZero(const C3DModel& m) {
    Bounds b = m.bounds();
    if (b.empty()) b.min = b.max = glm::vec3(0.0f);
    return b;
}

} // namespace

std::string infoText(const C3DModel& m) {
    Bounds b = boundsOrZero(m);
    std::string s;
    s += "file:       " + m.sourceName + "\n";
    s += "format:     " + std::string(m.format ? toString(*m.format) : "") + "\n";
    s += "meshes:     " + std::to_string(m.meshes.size()) + "\n";
    s += "triangles:  " + std::to_string(m.triangleCount()) + "\n";
    s += "vertices:   " + std::to_string(m.vertexCount()) + "\n";
    s += "materials:  " + std::to_string(m.materials.size()) + "\n";
    s += "textures:   " + std::to_string(m.textures.size());
    std::size_t found = 0;
    for (auto& t : m.textures) found += t.found();
    s += " (" + std::to_string(found) + " found)\n";
    s += "frames:     " + std::to_string(m.frameCount()) + "\n";
    s += "animations: " + std::to_string(m.animations.size()) + "\n";
    for (auto& a : m.animations)
        s += "  " + a.name + ": frames " + std::to_string(a.first) + ".." +
             std::to_string(a.first + a.count - 1) + "\n";
    s += "bounds:     min " + vec(b.min) + " max " + vec(b.max) + "\n";
    return s;
}

std::string infoJson(const C3DModel& m) {
    using Json = nlohmann::ordered_json;
    const Bounds b = boundsOrZero(m);
    auto point = [](const glm::vec3& v) { return Json::array({v.x, v.y, v.z}); };
    Json animations = Json::array();
    for (const auto& a : m.animations) animations.push_back({{"name", a.name}, {"first", a.first}, {"count", a.count}});
    const Json info = {{"format", m.format ? toString(*m.format) : ""},
                       {"meshes", m.meshes.size()},
                       {"triangles", m.triangleCount()},
                       {"vertices", m.vertexCount()},
                       {"materials", m.materials.size()},
                       {"frames", m.frameCount()},
                       {"animations", std::move(animations)},
                       {"bounds", {{"min", point(b.min)}, {"max", point(b.max)}}}};
    // Animation names come from the file in any encoding: bytes that are not UTF-8 become U+FFFD.
    return info.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace rtgi::convert
