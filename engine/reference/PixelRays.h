#pragma once
// One pixel's reference rays: origin, basis, ray interval and direction sequence. The
// reference integrator (ReferenceAO.cpp) and the screen-space limit (ScreenSpaceLimit.cpp)
// both build them here, so the limit marches exactly the rays the reference traced:
//
//     std::optional<PixelRays> px;
//     if (preparePixel(p, n, radius, originOffset, pixelSeed(seed, i), px))
//         for (std::uint32_t k = 0; k < rays; ++k) glm::vec3 w = px->direction(k);
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "reference/Hash.h"
#include "reference/Sampler.h"

namespace rtgi::reference {

struct PixelRays {
    glm::vec3 origin;
    Basis basis;
    float tnear, tfar;
    DirectionSampler sampler;

    // The k-th cosine-weighted direction about the normal.
    glm::vec3 direction(std::uint32_t k) const { return basis.toWorld(cosineHemisphere(sampler.point(k))); }
};

// Prepares a pixel; false when its position or normal is unusable. The origin is
// P + eps * n, eps = originOffset * max(1, |P|_inf) (ReferenceAO.h says why).
inline bool preparePixel(glm::vec3 p, glm::vec3 n, float radius, float originOffset, std::uint64_t seed,
                         std::optional<PixelRays>& out) {
    const float len = glm::length(n);
    if (!std::isfinite(len) || !(len > 0.0f) || !std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        return false;
    n /= len;
    const float magnitude = std::max({1.0f, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    const float eps = originOffset * magnitude;
    out.emplace(PixelRays{p + eps * n, Basis(n), eps, radius, DirectionSampler(seed)});
    return true;
}

// A pixel's seed: a hash of the run's seed and the pixel index, so results do not depend
// on which thread took the pixel.
inline std::uint64_t pixelSeed(std::uint64_t seed, std::size_t index) {
    return mix64(seed ^ mix64(std::uint64_t(index) + 0x2545f4914f6cdd1dull));
}

} // namespace rtgi::reference
