#pragma once
// How a model's bounds frame a view: the AO radius, the near and far planes, and the
// turn that stands a Z-up file (3DS, MD2) upright for the Y-up camera. The demo, the
// benchmarks and rtgi-tradeoff frame every loaded model with these rules.
//
//     const Bounds b = model.bounds();
//     const SceneFraming f = frameScene(b);
//     camera.setPerspective(glm::radians(60.0f), f.nearPlane, f.farPlane);
//     settings.radius = f.aoRadius;
//     if (isZUpFormat(model.format)) node.setRotation(zUpToYUp()), b = turnZUpToYUp(b);

#include <optional>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "model/C3DModel.h"
#include "model/ModelFormat.h"

namespace rtgi {

struct SceneFraming {
    glm::vec3 centre{0.0f}, size{0.0f};
    float extent = 0;      // the largest side (never below 1e-6)
    float diagonal = 0;    // length of the bounds' diagonal
    float aoRadius = 0;    // kAORadiusOfDiagonal of the diagonal
    float nearPlane = 0, farPlane = 0;   // extent / 1000 and extent * 10
};

// The AO radius as a fraction of the scene's diagonal: a few per cent reaches into
// corners and under furniture without darkening whole walls.
inline constexpr float kAORadiusOfDiagonal = 0.03f;

SceneFraming frameScene(const Bounds& bounds);

// Whether files of this format are authored Z-up (3DS: Sibenik's z is its height; an MD2
// character stands on z; STL), from the format registry. A model built in code is Y-up.
bool isZUpFormat(std::optional<ModelFormat> format);
// -90 degrees about +X: (x, y, z) -> (x, z, -y).
glm::quat zUpToYUp();
// The bounds of a Z-up box once turned by zUpToYUp(), exactly (no rotation rounding).
Bounds turnZUpToYUp(const Bounds& zUp);
// The box around `bounds`' eight corners moved by `transform`.
Bounds transformBounds(const Bounds& bounds, const glm::mat4& transform);

} // namespace rtgi
