#pragma once
// acos for the angle weights of vertex normals: inlined, and about twice the throughput
// of glibc 2.36's acosf (2.6 ns against 4.7 ns a call on a 2-core Debian 12 VM).
//
//     float a = rtgi::detail::fastAcos(std::clamp(c, -1.0f, 1.0f));
//
// For x in [0, 1], acos(x) / sqrt(1 - x) is smooth (it tends to sqrt(2) at x = 1, where
// acos has its square-root branch point), so a short polynomial P fits it well and
// acos(x) = sqrt(1 - x) * P(x); for x < 0, acos(x) = pi - acos(-x). The degree-7
// coefficients below are a weighted minimax fit (Lawson iterations, 40-digit arithmetic)
// of that absolute error: 1.3e-8 rad in exact arithmetic; evaluated in float the error is
// a few ulp of the result (below 1e-6 rad over [-1, 1], tested against std::acos).
// Input must be in [-1, 1]; NaN gives NaN, as std::acos does.
#include <cmath>

namespace rtgi::detail {

inline float fastAcos(float x) {
    const float a = std::fabs(x);
    // Estrin's scheme: four independent pairs, then two levels, instead of a chain of
    // seven dependent multiply-adds (Horner), so corners' evaluations overlap.
    const float a2 = a * a, a4 = a2 * a2;
    const float p01 = 1.5707963143179257f - 0.21459989234239269f * a;
    const float p23 = 0.088999263059528801f - 0.050312772248402219f * a;
    const float p45 = 0.031335431448360446f - 0.017808921213669189f * a;
    const float p67 = 0.0072453978523072977f - 0.0014414642870921615f * a;
    const float p = (p01 + p23 * a2) + (p45 + p67 * a2) * a4;
    const float r = std::sqrt(1.0f - a) * p;
    return x < 0.0f ? 3.14159265358979f - r : r;
}

} // namespace rtgi::detail
