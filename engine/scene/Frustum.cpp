#include "scene/Frustum.h"

#include <cmath>

#include "scene/CCamera.h"

namespace rtgi {
namespace {
// The box must lie this far beyond a plane, relative to the size of the terms that make
// up its distance, to be culled: GL transforms vertices in single precision, so a vertex
// that our double-precision test puts a rounding error outside may still be inside there.
constexpr double kSlack = 1e-5;
} // namespace

Frustum Frustum::of(const CCamera& camera, float aspect) {
    return Frustum(glm::dmat4(camera.projection(aspect)) * camera.viewDouble());
}

Frustum::Planes Frustum::planesFor(const glm::mat4& world) const {
    const glm::dmat4 m = clipFromWorld_ * glm::dmat4(world);
    // Row i of the clip-from-model matrix (glm stores columns).
    auto row = [&](int i) { return glm::dvec4(m[0][i], m[1][i], m[2][i], m[3][i]); };
    const glm::dvec4 w = row(3);
    return {w + row(0), w - row(0), w + row(1), w - row(1), w + row(2), w - row(2)};
}

bool Frustum::outside(const Planes& planes, const Bounds& box) {
    if (box.empty()) return false;
    const glm::dvec3 lo(box.min), hi(box.max);
    for (const glm::dvec4& p : planes) {
        // The box's corner furthest along the plane's normal: if even it is behind, all are.
        const glm::dvec3 far{p.x >= 0 ? hi.x : lo.x, p.y >= 0 ? hi.y : lo.y, p.z >= 0 ? hi.z : lo.z};
        const double d = p.x * far.x + p.y * far.y + p.z * far.z + p.w;
        const double scale = std::abs(p.x * far.x) + std::abs(p.y * far.y) + std::abs(p.z * far.z) + std::abs(p.w);
        if (d < -kSlack * scale) return true;   // NaN compares false: kept
    }
    return false;
}

double Frustum::nearestDistance(const glm::dvec4& p, const Bounds& box) {
    if (box.empty()) return 0.0;
    const glm::dvec3 lo(box.min), hi(box.max);
    const glm::dvec3 near{p.x >= 0 ? lo.x : hi.x, p.y >= 0 ? lo.y : hi.y, p.z >= 0 ? lo.z : hi.z};
    const double d = p.x * near.x + p.y * near.y + p.z * near.z + p.w;
    return std::isfinite(d) ? d : 0.0;   // a sort key must never be NaN
}

} // namespace rtgi
