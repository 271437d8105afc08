#pragma once
// What the screen-space limit's tests share: the camera (at the origin, looking down -z, 60
// degrees, 64x64 pixels), the reference and limit options of a view, and the mean of a value
// over a block of covered pixels.
#include <cstddef>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "reference/ReferenceAO.h"
#include "reference/ScreenSpaceLimit.h"

namespace rtgi::reference::test {

inline constexpr int kScreenSize = 64;
inline const ScreenProjection kScreenCamera{.scale = glm::vec2(1.7320508f)};

// The reference of `g` at `radius`, 256 rays a pixel, and the limit's options for the same
// rays at `thicknesses`: what a test compares a limit with.
inline ReferenceResult reference256(const ReferenceScene& scene, const GBufferSamples& g, float radius) {
    ReferenceOptions ro;
    ro.radius = radius;
    ro.minRays = ro.maxRays = 256;
    return computeReferenceAO(scene, g, ro);
}
inline ScreenSpaceLimitOptions sameRays(const ReferenceResult& ref, float radius, std::vector<float> thicknesses) {
    ScreenSpaceLimitOptions lo;
    lo.radius = radius;
    lo.thicknesses = std::move(thicknesses);
    lo.raysPerPixel = ref.rays;
    return lo;
}

// Mean over covered pixels with x in [x0, x1) and y in [y0, y1) of f(i).
template <class F>
double meanOver(const GBufferSamples& g, int x0, int x1, int y0, int y1, F f) {
    double sum = 0;
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(g.width) + std::size_t(x);
            if (!g.covered[i]) continue;
            sum += f(i);
            ++n;
        }
    EXPECT_GT(n, 0);
    return n ? sum / n : 0.0;
}

} // namespace rtgi::reference::test
