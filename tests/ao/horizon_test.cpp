// GTAO and visibility-bitmask AO (techniques/HorizonTechnique.h) against closed forms: a
// floor beside an infinite wall, where the cosine-weighted fraction of the hemisphere that
// rays of length R see blocked, at distance d from the wall, is
//     (acos(a) - a sqrt(1 - a^2)) / pi,  a = d / R < 1
// (a cosine-weighted direction is a uniform point of the unit disk; the wall blocks the
// part of the disk beyond a). A horizon method whose occluders are infinitely thick sees
// exactly that wall, so GTAO (no falloff) and the bitmask with thick occluders must follow
// it; the bitmask with thin occluders must see less of it.
#include <gtest/gtest.h>

#include <cmath>

#include "AOTestCases.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

double wallOcclusion(double a) { return a >= 1.0 ? 0.0 : (std::acos(a) - a * std::sqrt(1.0 - a * a)) / M_PI; }

constexpr float kRadius = 1.0f;
constexpr int kFrames = 8;   // rotations of the slices averaged (what temporal accumulation does)

// The floor y = 0 and the wall z = 0 (facing +z, 20 high), seen from the open side.
void wallScene(COffscreenRenderer& rig) {
    rig.resetScene();
    rig.add(makePlane(40, 40, 4));
    rig.add(makePlane(40, 20, 4), {0, 10, 0}, rotationX(90.0f));
    rig.camera().setPerspective(glm::radians(60.0f), 0.05f, 100.0f);
    rig.camera().lookAt({0.0f, 2.0f, 3.5f}, {0.0f, 0.4f, 0.4f});
}

// The mean occlusion of floor pixels within 1 of x = 0 and 0.025 of each distance, over
// kFrames frames.
std::vector<double> floorProfile(COffscreenRenderer& rig, const AOSettings& s, const std::vector<double>& distances) {
    std::vector<double> sum(distances.size(), 0.0);
    std::vector<std::size_t> count(distances.size(), 0);
    rig.render(s);
    const std::vector<glm::vec3> p = worldPositions(rig);
    for (int f = 0; f < kFrames; ++f) {
        rig.renderFrame();
        const std::vector<float> a = rig.occlusion().pixels;
        EXPECT_EQ(a.size(), p.size());
        for (std::size_t i = 0; i < a.size() && i < p.size(); ++i) {
            if (std::isnan(p[i].x) || std::abs(p[i].y) > 1e-3f || std::abs(p[i].x) > 1.0f) continue;
            for (std::size_t k = 0; k < distances.size(); ++k)
                if (std::abs(double(p[i].z) - distances[k] * kRadius) < 0.025) sum[k] += a[i], ++count[k];
        }
    }
    for (std::size_t k = 0; k < distances.size(); ++k) {
        EXPECT_GT(count[k], std::size_t(20 * kFrames)) << "too few floor pixels at d = " << distances[k];
        sum[k] /= double(std::max<std::size_t>(count[k], 1));
    }
    return sum;
}

const std::vector<double> kDistances = {0.1, 0.2, 0.35, 0.5, 0.7, 0.9, 1.3};

void expectWallProfile(const char* name, AOSettings s, double tolerance) {
    TestRenderer made("gl", 160, 160);
    RTGI_REQUIRE_RENDERER(made);
    wallScene(*made);
    s.samples = 256;
    s.radius = kRadius;
    s.set("slices", 8);
    const std::vector<double> got = floorProfile(*made, s, kDistances);
    for (std::size_t k = 0; k < kDistances.size(); ++k) {
        const double want = wallOcclusion(kDistances[k]);
        EXPECT_NEAR(got[k], want, tolerance) << name << " at d/R = " << kDistances[k];
        std::printf("[ info     ] %s d/R %.2f: occlusion %.4f, closed form %.4f\n", name, kDistances[k], got[k], want);
    }
    EXPECT_EQ((*made).device().validation().count(), 0u);
}

TEST(HorizonAnalytic, GTAOFollowsTheWallsCosineWeightedProfile) {
    AOSettings s{.method = AOMethod::GTAO};
    s.set("falloffRange", 0.0f).set("thinOccluder", 0.0f);
    expectWallProfile("GTAO", s, 0.02);
}

TEST(HorizonAnalytic, ThickBitmaskOccludersFollowTheWallsProfile) {
    AOSettings s{.method = AOMethod::Bitmask};
    s.set("thickness", 100.0f);
    expectWallProfile("Bitmask", s, 0.02);
}

} // namespace
} // namespace rtgi::test
