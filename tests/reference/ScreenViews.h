#pragma once
// What the screen-space limit's tests share: the camera (at the origin, looking down -z, 60
// degrees, 64x64 pixels) and the mean of a value over a block of covered pixels.
#include <cstddef>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include "reference/ReferenceAO.h"
#include "reference/ScreenSpaceLimit.h"

namespace rtgi::reference::test {

inline constexpr int kScreenSize = 64;
inline const ScreenProjection kScreenCamera{.scale = glm::vec2(1.7320508f)};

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
