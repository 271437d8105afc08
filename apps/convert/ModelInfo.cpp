#include "ModelInfo.h"

#include <cstdio>

#include "model/export/JsonText.h"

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
    s += "format:     " + m.format + "\n";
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
    Bounds b = boundsOrZero(m);
    std::string s = "{";
    s += "\"format\": " + jsonString(m.format);
    s += ", \"meshes\": " + std::to_string(m.meshes.size());
    s += ", \"triangles\": " + std::to_string(m.triangleCount());
    s += ", \"vertices\": " + std::to_string(m.vertexCount());
    s += ", \"materials\": " + std::to_string(m.materials.size());
    s += ", \"frames\": " + std::to_string(m.frameCount());
    s += ", \"animations\": [";
    for (std::size_t i = 0; i < m.animations.size(); ++i) {
        const auto& a = m.animations[i];
        s += (i ? ", " : "") + std::string("{\"name\": ") + jsonString(a.name) +
             ", \"first\": " + std::to_string(a.first) + ", \"count\": " + std::to_string(a.count) + "}";
    }
    s += "], \"bounds\": {\"min\": " + vec(b.min) + ", \"max\": " + vec(b.max) + "}}";
    return s + "\n";
}

} // namespace rtgi::convert
