// Corner normals (model/Normals.h) and the acos behind their angle weights.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include <glm/glm.hpp>

#include "model/Normals.h"
#include "model/detail/FastAcos.h"

using namespace rtgi;

namespace {

float floatFromBits(std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, 4);
    return f;
}

// The angle-weighted normal of corner c, from the definition: double precision,
// std::acos, every corner at the same position with a compatible mask (3DS rule).
glm::dvec3 referenceNormal(const std::vector<glm::vec3>& p, const std::vector<std::uint32_t>& t,
                           const std::vector<std::uint32_t>& g, std::size_t c) {
    auto faceNormal = [&](std::size_t f) {
        glm::dvec3 a(p[t[3 * f]]), b(p[t[3 * f + 1]]), d(p[t[3 * f + 2]]);
        return glm::normalize(glm::cross(b - a, d - a));
    };
    auto angle = [&](std::size_t corner) {
        const std::size_t f = corner / 3, k = corner % 3;
        glm::dvec3 a(p[t[corner]]), b(p[t[3 * f + (k + 1) % 3]]), d(p[t[3 * f + (k + 2) % 3]]);
        return std::acos(glm::dot(glm::normalize(b - a), glm::normalize(d - a)));
    };
    glm::dvec3 sum = faceNormal(c / 3) * angle(c);
    for (std::size_t j = 0; j < t.size(); ++j)
        if (j != c && t[j] == t[c] && (g[j / 3] & g[c / 3]) != 0) sum += faceNormal(j / 3) * angle(j);
    return glm::normalize(sum);
}

} // namespace

TEST(FastAcos, WithinAMicroradianOfStdAcos) {
    // Every 331st float of [0, 1] and its negation, and every float of the last 2^17 below
    // 1, where acos is steepest (its derivative is unbounded at 1).
    double worst = 0.0;
    auto check = [&](float x) {
        for (float s : {x, -x}) {
            const double e = std::fabs(double(detail::fastAcos(s)) - std::acos(double(s)));
            worst = std::max(worst, e);
        }
    };
    const std::uint32_t one = 0x3F800000u;
    for (std::uint32_t u = 0; u < one; u += 331) check(floatFromBits(u));
    for (std::uint32_t u = one - (1u << 17); u <= one; ++u) check(floatFromBits(u));
    EXPECT_LT(worst, 1e-6) << "max |fastAcos - acos| over [-1, 1]";
    EXPECT_EQ(detail::fastAcos(1.0f), 0.0f);
    EXPECT_NEAR(detail::fastAcos(-1.0f), 3.14159265358979, 1e-6);
    EXPECT_NEAR(detail::fastAcos(0.0f), 1.5707963267949, 1e-6);
    EXPECT_TRUE(std::isnan(detail::fastAcos(std::nanf(""))));
}

TEST(Normals, MatchTheAngleWeightedDefinition) {
    // A wavy grid with mixed smoothing masks: shared bits smooth, group 0 is flat.
    const int n = 9;
    std::vector<glm::vec3> p;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x)
            p.push_back({float(x), float(y) * 1.3f, std::sin(0.9f * float(x)) * std::cos(0.5f * float(y))});
    std::vector<std::uint32_t> t, g;
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const std::uint32_t v = std::uint32_t(y * n + x);
            t.insert(t.end(), {v, v + 1, v + n + 1, v, v + n + 1, v + n});
            g.push_back(1u << (x % 3));
            g.push_back(x == 4 && y == 4 ? 0u : (1u << (y % 2)) | 4u);
        }
    std::vector<glm::vec3> out;
    computeCornerNormals(p, t, g, SmoothingMode::Bitmask, out);
    ASSERT_EQ(out.size(), t.size());
    double worst = 0.0;
    for (std::size_t c = 0; c < t.size(); ++c) {
        const glm::dvec3 want = g[c / 3] ? referenceNormal(p, t, g, c) : glm::normalize(glm::cross(
            glm::dvec3(p[t[c / 3 * 3 + 1]] - p[t[c / 3 * 3]]), glm::dvec3(p[t[c / 3 * 3 + 2]] - p[t[c / 3 * 3]])));
        worst = std::max(worst, glm::length(glm::dvec3(out[c]) - want));
    }
    EXPECT_LT(worst, 2e-6) << "largest distance from the double-precision, std::acos normal";
}

TEST(Normals, OneSmoothingSetGivesIdenticalBits) {
    // A non-planar fan around vertex 0 in one group: every corner at 0 smooths with every
    // other, so all get the same bits and the loaders' exact dedupe merges them.
    std::vector<glm::vec3> p = {{0, 0, 1}};
    const int spokes = 7;
    for (int i = 0; i < spokes; ++i) {
        const float a = 6.2831853f * float(i) / float(spokes);
        p.push_back({std::cos(a), std::sin(a), 0.3f * float(i % 3)});
    }
    std::vector<std::uint32_t> t, g;
    for (int i = 0; i < spokes; ++i) {
        t.insert(t.end(), {0u, std::uint32_t(1 + i), std::uint32_t(1 + (i + 1) % spokes)});
        g.push_back(i == 3 ? 2u : 1u);  // face 3 alone in group 2: a mixed star
    }
    std::vector<glm::vec3> out;
    computeCornerNormals(p, t, g, SmoothingMode::Bitmask, out);
    for (int i = 1; i < spokes; ++i) {
        if (i == 3) continue;
        EXPECT_EQ(0, std::memcmp(&out[0], &out[3 * std::size_t(i)], sizeof(glm::vec3))) << "face " << i;
    }
    EXPECT_NE(out[0], out[9]);
    EXPECT_NEAR(glm::length(out[0]), 1.0f, 1e-6f);
}
