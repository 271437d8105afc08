// GTAO and visibility-bitmask AO (techniques/HorizonTechnique.h) against closed forms: a
// floor beside an infinite wall, where the cosine-weighted fraction of the hemisphere that
// rays of length R see blocked, at distance d from the wall, is
//     (acos(a) - a sqrt(1 - a^2)) / pi,  a = d / R < 1
// (a cosine-weighted direction is a uniform point of the unit disk; the wall blocks the
// part of the disk beyond a). A horizon method whose occluders are infinitely thick sees
// exactly that wall, so GTAO (no falloff) and the bitmask with thick occluders must follow
// it. And the halo a horizon method leaves around a thin pole in front of a wall: the
// bitmask with thin occluders must leave much less of it than GTAO, whose occluders are
// infinitely thick.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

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

// A pole 0.06 square and 3 high, half a radius in front of a wall; the mean occlusion of
// the wall's pixels beside the pole on screen (what a pole that thin barely occludes: each
// of them sees it within a narrow strip of directions, a few percent of the hemisphere).
double haloBesidePole(COffscreenRenderer& rig, const AOSettings& s) {
    rig.resetScene();
    rig.add(makePlane(40, 20, 4), {0, 10, 0}, rotationX(90.0f));
    rig.add(makeBox({0.06f, 3.0f, 0.06f}), {0, 1.5f, 0.5f});
    rig.camera().setPerspective(glm::radians(40.0f), 0.05f, 100.0f);
    rig.camera().lookAt({0.0f, 1.5f, 4.0f}, {0.0f, 1.5f, 0.0f});
    rig.render(s);
    const std::vector<glm::vec3> p = worldPositions(rig);
    double sum = 0;
    std::size_t count = 0;
    for (int f = 0; f < kFrames; ++f) {
        rig.renderFrame();
        const std::vector<float> a = rig.occlusion().pixels;
        for (std::size_t i = 0; i < a.size() && i < p.size(); ++i)
            if (!std::isnan(p[i].x) && std::abs(p[i].z) < 1e-3f && std::abs(p[i].x) < 0.3f && std::abs(p[i].y - 1.5f) < 0.5f)
                sum += a[i], ++count;
    }
    EXPECT_GT(count, std::size_t(100 * kFrames));
    return sum / double(std::max<std::size_t>(count, 1));
}

TEST(HorizonAnalytic, ThinBitmaskOccludersLeaveNoHaloBehindAPole) {
    TestRenderer made("gl", 128, 128);
    RTGI_REQUIRE_RENDERER(made);
    AOSettings gtao{.method = AOMethod::GTAO, .samples = 64, .radius = kRadius};
    gtao.set("falloffRange", 0.0f).set("slices", 4);
    AOSettings bitmask = gtao;
    bitmask.method = AOMethod::Bitmask;
    bitmask.set("thickness", 0.1f);
    const double horizonHalo = haloBesidePole(*made, gtao), bitmaskHalo = haloBesidePole(*made, bitmask);
    std::printf("[ info     ] wall beside a thin pole: GTAO %.4f, bitmask (thickness 0.1) %.4f\n", horizonHalo, bitmaskHalo);
    EXPECT_GT(horizonHalo, 0.1) << "the scene should show GTAO's halo";
    EXPECT_LT(bitmaskHalo, 0.5 * horizonHalo);
    EXPECT_LT(bitmaskHalo, 0.06);
    EXPECT_EQ((*made).device().validation().count(), 0u);
}

// GTAO's multi-bounce fit brightens the lit frame where there is occlusion, never darkens
// it, and leaves the AO buffer that metrics read as it was. Each render is a fresh rig's
// first frame, so both have the same slice rotations.
TEST(HorizonMultiBounce, BrightensTheFrameAndLeavesTheAOBufferAlone) {
    struct Result {
        std::vector<float> ao;
        CImage frame;
    };
    auto render = [](COffscreenRenderer& rig, bool multiBounce) {
        wallScene(rig);
        rig.scene().lights().push_back({.name = "key", .position = {0.0f, 3.0f, 3.0f}, .intensity = 0.3f, .range = 10.0f});
        rig.scene().ambientStrength = 0.8f;
        rig.render({.method = AOMethod::GTAO, .radius = kRadius, .multiBounce = multiBounce});
        EXPECT_EQ(rig.device().validation().count(), 0u);
        return Result{rig.occlusion().pixels, rig.frameImage()};
    };
    TestRenderer first("gl", 96, 96), second("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(first);
    RTGI_REQUIRE_RENDERER(second);
    const std::optional<Result> plain = render(*first, false), bounced = render(*second, true);
    EXPECT_EQ(bounced->ao, plain->ao) << "the AO buffer is the technique's, whatever the composite does";
    ASSERT_EQ(bounced->frame.pixels.size(), plain->frame.pixels.size());
    std::size_t brighter = 0, darker = 0;
    for (std::size_t i = 0; i < plain->frame.pixels.size(); ++i) {
        if (i % 4 == 3) continue;
        if (bounced->frame.pixels[i] < plain->frame.pixels[i]) ++darker;
        if (bounced->frame.pixels[i] > plain->frame.pixels[i] + 1) ++brighter;
    }
    EXPECT_EQ(darker, 0u);
    EXPECT_GT(brighter, 100u) << "occluded pixels near the wall should brighten";
}

// With aoOnAllLight the composite multiplies the direct light by the visibility too: the
// frame is darker where there is occlusion and the same where there is none; the AO buffer
// is the technique's either way.
TEST(CompositeOptions, AOOnAllLightDarkensTheDirectLightWhereOccluded) {
    auto render = [](COffscreenRenderer& rig, bool allLight) {
        wallScene(rig);
        rig.scene().lights().push_back({.name = "key", .position = {0.0f, 3.0f, 3.0f}, .intensity = 0.6f, .range = 10.0f});
        rig.render({.method = AOMethod::GTAO, .radius = kRadius, .aoOnAllLight = allLight});
        EXPECT_EQ(rig.device().validation().count(), 0u);
        return std::pair(rig.occlusion().pixels, rig.frameImage());
    };
    TestRenderer first("gl", 96, 96), second("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(first);
    RTGI_REQUIRE_RENDERER(second);
    const auto [ambientAO, ambientOnly] = render(*first, false);
    const auto [allAO, all] = render(*second, true);
    EXPECT_EQ(allAO, ambientAO);
    std::size_t darker = 0, brighter = 0, openChanged = 0;
    for (std::size_t i = 0; i < all.pixels.size(); ++i) {
        if (i % 4 == 3) continue;
        const float ao = ambientAO[i / 4];
        if (all.pixels[i] > ambientOnly.pixels[i]) ++brighter;
        if (ao > 0.2f && all.pixels[i] + 2 < ambientOnly.pixels[i]) ++darker;
        if (ao == 0.0f && all.pixels[i] != ambientOnly.pixels[i]) ++openChanged;
    }
    EXPECT_EQ(brighter, 0u);
    EXPECT_EQ(openChanged, 0u) << "unoccluded pixels changed";
    EXPECT_GT(darker, 100u) << "occluded pixels should lose direct light too";
}

// finalPower raises GTAO's visibility to that power, pixel by pixel (the AO before any
// denoise or accumulation: both off here).
TEST(HorizonAnalytic, FinalPowerRaisesTheVisibility) {
    TestRenderer made("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(made);
    wallScene(*made);
    AOSettings s{.method = AOMethod::GTAO, .radius = kRadius, .denoise = false, .temporal = false};
    made->render(s);
    const std::vector<float> linear = made->occlusion().pixels;
    s.set("finalPower", 2.0f);
    made->render(s);
    const std::vector<float> squared = made->occlusion().pixels;
    ASSERT_EQ(linear.size(), squared.size());
    double worst = 0;
    std::size_t occluded = 0;
    for (std::size_t i = 0; i < linear.size(); ++i) {
        const double v = 1.0 - linear[i];
        worst = std::max(worst, std::abs((1.0 - squared[i]) - v * v));
        if (linear[i] > 0.1f) ++occluded;
    }
    EXPECT_GT(occluded, 100u) << "the wall must occlude the floor";
    EXPECT_LT(worst, 2e-3) << "fp16 AO: a few 1e-4";
    EXPECT_EQ(made->device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
