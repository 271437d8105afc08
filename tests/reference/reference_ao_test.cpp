// Point queries against scenes whose AO is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "TestScenes.h"
#include "core/Error.h"
#include "reference/ReferenceAO.h"

using namespace rtgi::reference;
using rtgi::reference::test::Mesh;
using rtgi::reference::test::wallAO;

namespace {
constexpr int kRays = 2048;
const glm::vec3 up(0, 0, 1);
} // namespace

TEST(ReferenceAO, OpenPlaneIsUnoccluded) {
    Mesh m;
    m.floor(1e4f);
    const ReferenceScene s = m.build();
    for (glm::vec3 p : {glm::vec3(0), glm::vec3(3.5f, -2.25f, 0), glm::vec3(-100, 40, 0)})
        EXPECT_NEAR(occlusionAt(s, p, up, 2.0f, kRays, 1), 0.0f, 0.01f);
}

TEST(ReferenceAO, InsideSmallClosedBoxIsFullyOccluded) {
    Mesh m;
    m.box(glm::vec3(-0.5f), glm::vec3(0.5f)); // corner at 0.87 < radius 2
    const ReferenceScene s = m.build();
    for (glm::vec3 n : {up, glm::vec3(1, 0, 0), glm::normalize(glm::vec3(-1, 2, 3))})
        EXPECT_NEAR(occlusionAt(s, glm::vec3(0), n, 2.0f, kRays, 3), 1.0f, 0.01f);
}

TEST(ReferenceAO, FloorNextToWallMatchesSegmentArea) {
    Mesh m;
    const float radius = 2.0f;
    m.floor(200.0f);
    m.wall(0.0f, 200.0f); // the wall is x = 0; points stand at x = -h
    const ReferenceScene s = m.build();
    for (double a : {0.05, 0.2, 0.5, 0.8, 0.97, 1.5}) {
        const float h = float(a * radius);
        const double want = wallAO(h, radius);
        EXPECT_NEAR(occlusionAt(s, glm::vec3(-h, 0.3f, 0), up, radius, kRays, 11), want, 0.01) << "a = " << a;
    }
}

// The same scenes 1e6 units from the origin, where a float's spacing is 1/16: the origin
// offset scales with |P| so the surface P lies on never occludes its own rays. A scene
// there is only meaningful at a matching scale, so the radius is 1000.
TEST(ReferenceAO, FarFromOriginStaysAccurate) {
    const glm::vec3 far(1e6f, -1e6f, 1e6f);
    const float radius = 1000.0f;
    {
        Mesh m;
        m.offset = far;
        m.floor(1e5f);
        EXPECT_NEAR(occlusionAt(m.build(), far, up, radius, kRays, 5), 0.0f, 0.01f);
    }
    {
        Mesh m;
        m.offset = far;
        m.box(glm::vec3(-250), glm::vec3(250));
        EXPECT_NEAR(occlusionAt(m.build(), far, glm::normalize(glm::vec3(1, 1, 1)), radius, kRays, 5), 1.0f, 0.01f);
    }
    {
        Mesh m;
        m.offset = far;
        m.floor(1e5f);
        m.wall(0.0f, 1e5f);
        const glm::vec3 p = far + glm::vec3(-500, 0, 0);
        EXPECT_NEAR(occlusionAt(m.build(), p, up, radius, kRays, 5), wallAO(500, radius), 0.01);
    }
}

// Over many seeds, the RMS error against the analytic answer must fall at least as fast
// as Monte Carlo's 1/sqrt(N) (4x rays -> half the error); scrambled Sobol does better on
// this discontinuous integrand (about N^-3/4). The estimator must also be unbiased, and
// the binomial error the integrator reports must bound the actual error.
TEST(ReferenceAO, ConvergesWithMoreRays) {
    Mesh m;
    const float radius = 1.0f;
    m.floor(100.0f);
    m.wall(0.0f, 100.0f);
    const ReferenceScene s = m.build();
    const float h = 0.37f;
    const double want = wallAO(h, radius);
    const int seeds = 300;
    double rms[3] = {}, mean[3] = {};
    const int rays[3] = {64, 256, 1024};
    for (int k = 0; k < 3; ++k) {
        for (int seed = 0; seed < seeds; ++seed) {
            const double e = occlusionAt(s, glm::vec3(-h, 0, 0), up, radius, rays[k], std::uint64_t(1000 + seed)) - want;
            rms[k] += e * e;
            mean[k] += e;
        }
        rms[k] = std::sqrt(rms[k] / seeds);
        mean[k] /= seeds;
        const double binomial = std::sqrt(want * (1 - want) / rays[k]);
        std::printf("rays %5d: rms error %.5f (binomial %.5f), mean error %+.5f\n", rays[k], rms[k], binomial, mean[k]);
        EXPECT_LT(rms[k], binomial) << rays[k];
        EXPECT_LT(std::abs(mean[k]), 4 * rms[k] / std::sqrt(double(seeds)) + 1e-4) << "biased at " << rays[k];
    }
    EXPECT_LT(rms[1] / rms[0], 0.6);
    EXPECT_LT(rms[2] / rms[1], 0.6);
    EXPECT_GT(rms[1] / rms[0], 0.15); // still a real estimator, not an accident of the geometry
}

TEST(ReferenceAO, DeterministicPerSeed) {
    Mesh m;
    m.floor(100.0f);
    m.wall(0.0f, 100.0f);
    const ReferenceScene s = m.build();
    const glm::vec3 p(-0.5f, 0, 0);
    EXPECT_EQ(occlusionAt(s, p, up, 1.0f, 300, 9), occlusionAt(s, p, up, 1.0f, 300, 9));
    EXPECT_NE(occlusionAt(s, p, up, 1.0f, 300, 9), occlusionAt(s, p, up, 1.0f, 300, 10));
}

// A ceiling at height d over a floor: a ray reaches it within R when cos(theta) >= d/R,
// and P(cos(theta) < c) = c^2 under the cosine pdf, so AO = 1 - (d/R)^2 — whichever way
// the ceiling faces.
TEST(ReferenceAO, CeilingOccludesFromEitherSide) {
    const float d = 0.5f, radius = 2.0f;
    const double want = 1.0 - (d / radius) * (d / radius);
    for (bool flip : {false, true}) {
        Mesh m;
        m.floor(100.0f);
        if (flip)
            m.quad({-100, -100, d}, {-100, 100, d}, {100, 100, d}, {100, -100, d});
        else
            m.quad({-100, -100, d}, {100, -100, d}, {100, 100, d}, {-100, 100, d});
        EXPECT_NEAR(occlusionAt(m.build(), glm::vec3(0), up, radius, kRays, 1), want, 0.01) << "flipped " << flip;
    }
}

TEST(ReferenceScene, RejectsMalformedInput) {
    const std::vector<float> xyz = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    EXPECT_THROW(ReferenceScene(std::span<const float>(xyz).first(8), std::vector<std::uint32_t>{0, 1, 2}), rtgi::Error);
    EXPECT_THROW(ReferenceScene(xyz, std::vector<std::uint32_t>{0, 1}), rtgi::Error);
    EXPECT_THROW(ReferenceScene(xyz, std::vector<std::uint32_t>{0, 1, 3}), rtgi::Error);
    std::vector<float> nan = xyz;
    nan[4] = std::nanf("");
    EXPECT_THROW(ReferenceScene(nan, std::vector<std::uint32_t>{0, 1, 2}), rtgi::Error);
    const ReferenceScene empty(std::span<const float>{}, std::span<const std::uint32_t>{});
    EXPECT_EQ(empty.triangleCount(), 0u);
    EXPECT_EQ(occlusionAt(empty, glm::vec3(0), up, 1.0f, 64, 1), 0.0f);
    EXPECT_THROW(occlusionAt(empty, glm::vec3(0), glm::vec3(0), 1.0f, 64, 1), rtgi::Error);
}

TEST(ReferenceScene, GeometryHashFollowsContent) {
    Mesh a, b;
    a.floor(10.0f);
    b.floor(10.0f);
    EXPECT_EQ(a.build().geometryHash(), b.build().geometryHash());
    b.xyz[0] += 1e-3f;
    EXPECT_NE(a.build().geometryHash(), b.build().geometryHash());
    const ReferenceScene s = a.build();
    EXPECT_EQ(s.triangleCount(), 2u);
    EXPECT_EQ(s.boundsMin(), glm::vec3(-10, -10, 0));
    EXPECT_EQ(s.boundsMax(), glm::vec3(10, 10, 0));
}
