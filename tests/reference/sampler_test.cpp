#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

#include "reference/Sampler.h"

using namespace rtgi::reference;

TEST(ReferenceSampler, SobolFirstPoints) {
    const double want1[] = {0.0, 0.5, 0.75, 0.25, 0.625, 0.125, 0.375, 0.875};
    for (std::uint32_t i = 0; i < 8; ++i) {
        EXPECT_DOUBLE_EQ(sobol1(i) / 4294967296.0, want1[i]) << i;
    }
    EXPECT_EQ(sobol0(1), 1u << 31);
    EXPECT_EQ(sobol0(2), 1u << 30);
    EXPECT_EQ(sobol0(3), 3u << 30);
}

// Every prefix of 2^k scrambled points is a (0,k,2)-net: each elementary box of area
// 2^-k holds exactly one point. Adaptive batches rely on this.
TEST(ReferenceSampler, ScrambledPrefixesAreNets) {
    for (std::uint64_t seed : {1ull, 42ull, 0xdeadbeefull}) {
        DirectionSampler s(seed);
        for (int k : {4, 8, 10}) {
            const std::uint32_t n = 1u << k;
            for (int j = 0; j <= k; ++j) {
                std::set<std::uint32_t> cells;
                for (std::uint32_t i = 0; i < n; ++i) {
                    const glm::vec2 u = s.point(i);
                    const auto cx = std::uint32_t(u.x * float(1u << j)), cy = std::uint32_t(u.y * float(1u << (k - j)));
                    cells.insert(cx * (1u << (k - j)) + cy);
                }
                EXPECT_EQ(cells.size(), n) << "seed " << seed << " k " << k << " j " << j;
            }
        }
    }
}

TEST(ReferenceSampler, DifferentSeedsDiffer) {
    DirectionSampler a(1), b(2);
    int same = 0;
    for (std::uint32_t i = 0; i < 64; ++i) same += a.point(i) == b.point(i);
    EXPECT_LT(same, 2);
}

// Under pdf cos(theta)/pi, E[cos theta] = 2/3 and directions stay in the hemisphere.
TEST(ReferenceSampler, CosineHemisphereMoments) {
    DirectionSampler s(7);
    const glm::vec3 n = glm::normalize(glm::vec3(0.3f, -0.8f, 0.52f));
    const Basis b(n);
    double sumCos = 0, sumX = 0;
    const int count = 4096;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 local = cosineHemisphere(s.point(std::uint32_t(i)));
        EXPECT_NEAR(glm::length(local), 1.0f, 1e-5f);
        const glm::vec3 w = b.toWorld(local);
        EXPECT_NEAR(glm::length(w), 1.0f, 1e-5f);
        EXPECT_GE(glm::dot(w, n), -1e-6f);
        sumCos += glm::dot(w, n);
        sumX += glm::dot(w, b.t);
    }
    EXPECT_NEAR(sumCos / count, 2.0 / 3.0, 1e-3);
    EXPECT_NEAR(sumX / count, 0.0, 1e-3);
}

TEST(ReferenceSampler, BasisIsOrthonormal) {
    for (glm::vec3 n : {glm::vec3(0, 0, 1), glm::vec3(0, 0, -1), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(1, 2, -3)),
                        glm::normalize(glm::vec3(1e-4f, 0, -1))}) {
        const Basis b(n);
        EXPECT_NEAR(glm::dot(b.t, b.b), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(b.t, n), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::dot(b.b, n), 0.0f, 1e-5f);
        EXPECT_NEAR(glm::length(b.t), 1.0f, 1e-5f);
        EXPECT_NEAR(glm::length(b.b), 1.0f, 1e-5f);
    }
}
