#include "scene/SceneFraming.h"

#include <algorithm>

namespace rtgi {

SceneFraming frameScene(const Bounds& b) {
    SceneFraming f;
    f.size = b.max - b.min;
    f.centre = (b.min + b.max) * 0.5f;
    f.extent = std::max({f.size.x, f.size.y, f.size.z, 1e-6f});
    f.diagonal = glm::length(f.size);
    f.aoRadius = kAORadiusOfDiagonal * f.diagonal;
    f.nearPlane = f.extent * 1e-3f;
    f.farPlane = f.extent * 10.0f;
    return f;
}

bool isZUpFormat(std::optional<ModelFormat> format) { return format && formatInfo(*format).zUp; }

glm::quat zUpToYUp() { return glm::angleAxis(glm::radians(-90.0f), glm::vec3(1, 0, 0)); }

Bounds turnZUpToYUp(const Bounds& z) {
    Bounds b;
    b.add({z.min.x, z.min.z, -z.max.y});
    b.add({z.max.x, z.max.z, -z.min.y});
    return b;
}

Bounds transformBounds(const Bounds& b, const glm::mat4& t) {
    Bounds out;
    for (int c = 0; c < 8; ++c)
        out.add(glm::vec3(t * glm::vec4(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z, 1)));
    return out;
}

} // namespace rtgi
