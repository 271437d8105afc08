#pragma once
// What the AO tests share beside the renderer (TestRenderer.h): the method variants they
// sweep, rotations for building scenes, and world positions from the G-buffer's depth.
#include <cmath>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "Readback.h"
#include "TestRenderer.h"
#include "ao/CAORenderer.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"
#include "core/Log.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi::test {

inline glm::quat rotationX(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(1, 0, 0)); }
inline glm::quat rotationY(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 1, 0)); }
inline glm::quat rotationZ(float degrees) { return glm::angleAxis(glm::radians(degrees), glm::vec3(0, 0, 1)); }

// World position of every G-buffer pixel with a surface (NaN where none), from the linear
// depth the way the shaders reconstruct it; rows top first, as the renderer's readbacks.
inline std::vector<glm::vec3> worldPositions(COffscreenRenderer& r) {
    const FloatImage d = r.depth();
    const std::uint32_t width = r.width(), height = r.height();
    const glm::mat4 proj = r.camera().projection(float(width) / float(height));
    const glm::dmat4 inv = glm::inverse(r.camera().viewDouble());
    std::vector<glm::vec3> out(d.pixels.size(), glm::vec3(NAN));
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) {
            const float z = d.at(int(x), int(y));
            if (!(z > 0.0f)) continue;
            // Row y from the top is row height-1-y from the bottom, where NDC y = -1.
            const glm::vec2 ndc((float(x) + 0.5f) / float(width) * 2.0f - 1.0f,
                                (float(height - 1 - y) + 0.5f) / float(height) * 2.0f - 1.0f);
            const glm::dvec4 v(double(ndc.x) * z / proj[0][0], double(ndc.y) * z / proj[1][1], -double(z), 1.0);
            out[std::size_t(y) * width + x] = glm::vec3(inv * v);
        }
    return out;
}

// One AO method variant the tests sweep (the registry's cases, techniques/TechniqueRegistry.h).
struct MethodCase {
    const char* name;
    ao::AOSettings settings;   // the method and the parameter the case fixes
    // `s` with this case's method and parameter.
    ao::AOSettings applied(ao::AOSettings s) const {
        s.method = settings.method;
        for (const auto& [key, value] : settings.parameters) s.set(key, value);
        return s;
    }
};
// Test names and failure messages print the case's name, not its bytes.
inline void PrintTo(const MethodCase& m, std::ostream* os) { *os << m.name; }
inline const std::vector<MethodCase>& methodCases() {
    static const std::vector<ao::TechniqueCase> cases = ao::techniqueCases();
    static const std::vector<MethodCase> out = [] {
        std::vector<MethodCase> v;
        for (const auto& c : cases) v.push_back({c.name.c_str(), c.settings});
        return v;
    }();
    return out;
}
inline MethodCase methodCase(std::string_view name) {
    for (const MethodCase& m : methodCases())
        if (m.name == name) return m;
    throw Error("test", "no technique case " + std::string(name));
}

} // namespace rtgi::test
