// GTAO's and the bitmask's bent normals (the bentNormals parameter, shaders/horizon.frag):
// the mean direction of the unoccluded cosine-weighted directions.
//  - An unoccluded plane's bent normal is its normal, at every pitch.
//  - A floor point at distance d from an infinite wall, with rays of length R, has a closed
//    set of unoccluded directions: cosine-weighted directions project uniformly onto the
//    unit disk, and those that reach the wall are the disk's segment beyond a = d/R towards
//    it. The bent normal is the mean of the unprojected disk points outside the segment,
//    which the test integrates; the methods must tilt away from the wall by that angle.
//  - Off, nothing is allocated; the "bent" view shows what the technique wrote.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "AOTestCases.h"
#include "WallScene.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

AOSettings bentSettings(AOMethod method, int samples, float radius, bool half = false) {
    AOSettings s{.method = method, .samples = samples, .radius = radius};
    s.denoise = false;
    s.temporal = false;
    s.halfResolution = half;
    s.set("bentNormals", 1.0f);
    return s;
}

// The bent normal's angle from the floor's up axis towards +z (away from a wall at z = 0
// facing +z), for a floor point at d = a R: the mean over the unit disk's points (x, z)
// with z > -a of the direction (x, sqrt(1 - x^2 - z^2), z), by a midpoint rule.
double exactTiltDegrees(double a) {
    constexpr int n = 400;
    double up = 0, towards = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double x = -1.0 + (i + 0.5) * 2.0 / n, z = -1.0 + (j + 0.5) * 2.0 / n;
            const double r2 = x * x + z * z;
            if (r2 >= 1.0 || z <= -a) continue;
            up += std::sqrt(1.0 - r2);
            towards += z;
        }
    return std::atan2(towards, up) * 180.0 / M_PI;
}

struct BentImage {
    std::vector<float> rgba;   // RGBA32F, rows top first
    std::uint32_t width = 0, height = 0;
};

BentImage readBent(COffscreenRenderer& rig) {
    BentImage b;
    const render::TextureHandle t = rig.ao().bentNormalTexture();
    const auto* rec = rig.device().texture(t);
    if (!rec) return b;
    b.width = rec->width;
    b.height = rec->height;
    b.rgba = rig.readFloat(t, 4).pixels;
    return b;
}

TEST(BentNormals, OffAllocatesNothingOnMakesOneTargetAtTheAOSize) {
    TestRenderer made("gl", 96, 64);
    RTGI_REQUIRE_RENDERER(made);
    made->resetScene();
    made->add(makePlane(20, 20, 2));
    made->camera().lookAt({0, 2, 3}, {0, 0, 0});
    auto hasBent = [&] {
        for (const auto& a : made->ao().allocations())
            if (a.name == "ao.bentNormals") return true;
        return false;
    };
    AOSettings off{.method = AOMethod::GTAO, .samples = 16, .radius = 0.5f};
    made->render(off);
    EXPECT_FALSE(hasBent());
    EXPECT_FALSE(made->ao().bentNormalTexture().valid());
    for (const bool half : {false, true}) {
        made->render(bentSettings(AOMethod::Bitmask, 16, 0.5f, half));
        EXPECT_TRUE(hasBent()) << (half ? "half" : "full");
        const BentImage b = readBent(*made);
        EXPECT_EQ(b.width, half ? 48u : 96u);
        EXPECT_EQ(b.height, half ? 32u : 64u);
    }
    // SSAO makes none: the parameter is the horizon techniques' only.
    made->render(bentSettings(AOMethod::SSAO, 16, 0.5f));
    EXPECT_FALSE(hasBent());
    EXPECT_FALSE(made->ao().bentNormalTexture().valid());
    EXPECT_EQ(made->device().validation().count(), 0u);
}

TEST(BentNormals, UnoccludedPlaneBendsNothingAtAnyPitch) {
    TestRenderer made("gl", 131, 97);
    RTGI_REQUIRE_RENDERER(made);
    made->resetScene();
    made->add(makePlane(2e4f, 2e4f, 8));
    for (const AOMethod method : {AOMethod::GTAO, AOMethod::Bitmask})
        for (const float height : {0.05f, 2.0f, 200.0f})
            for (const float pitch : {-5.0f, -30.0f, -60.0f, -89.0f}) {
                made->camera().setPerspective(glm::radians(60.0f), height * 0.01f, 3e4f);
                made->camera().setPosition({0.0f, height, 0.0f});
                made->camera().setYawPitch(glm::radians(30.0f), glm::radians(pitch));
                made->render(bentSettings(method, 16, height * 0.5f));
                const BentImage b = readBent(*made);
                const std::vector<float> n = made->readFloat(made->ao().gbufferTextures().normal, 4).pixels;
                ASSERT_EQ(b.rgba.size(), n.size());
                double worst = 0;
                std::size_t surfaces = 0;
                for (std::size_t i = 0; i < b.rgba.size(); i += 4) {
                    for (int c = 0; c < 4; ++c) ASSERT_TRUE(std::isfinite(b.rgba[i + c])) << toString(method);
                    if (b.rgba[i + 3] < 0.5f) continue;
                    ++surfaces;
                    const glm::vec3 bent(b.rgba[i], b.rgba[i + 1], b.rgba[i + 2]), normal(n[i], n[i + 1], n[i + 2]);
                    worst = std::max(worst, double(glm::length(bent - glm::normalize(normal))));
                }
                EXPECT_GT(surfaces, b.rgba.size() / 4 / 4);
                // Half precision holds a unit vector to about 1e-3.
                EXPECT_LE(worst, 2e-3) << toString(method) << ", height " << height << ", pitch " << pitch;
            }
}

constexpr float kRadius = 1.0f;

TEST(BentNormals, FloorNearAWallTiltsAwayByTheClosedFormAngle) {
    constexpr std::uint32_t kSize = 128;
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    wallScene(rig, kRadius);
    // Bands of d / R; past 1 nothing is occluded and the tilt is 0.
    constexpr double kBands[] = {0.1, 0.3, 0.5, 0.7, 0.9, 1.2};
    constexpr double kHalfBand = 0.05;
    // Measured (8 slices, 256 samples): within 1.1 degrees of the closed form in every band.
    constexpr double kToleranceDegrees = 1.5;
    for (const AOMethod method : {AOMethod::GTAO, AOMethod::Bitmask}) {
        AOSettings s = bentSettings(method, 256, kRadius);
        s.set("slices", 8.0f);
        if (method == AOMethod::GTAO) s.set("falloffRange", 0.0f);
        else s.set("thickness", 100.0f);   // the closed form's wall is solid
        rig.render(s, 0.0, 8);
        const BentImage b = readBent(rig);
        ASSERT_EQ(b.rgba.size(), std::size_t(kSize) * kSize * 4);
        const std::vector<glm::vec3> world = worldPositions(rig);
        const glm::dmat3 worldFromView = glm::inverse(glm::dmat3(rig.camera().viewDouble()));
        std::printf("[ info     ] %s: d/R, tilt away from the wall (degrees), closed form:", toString(method).data());
        for (const double d : kBands) {
            double sum = 0;
            std::size_t count = 0;
            for (std::size_t i = 0; i < world.size(); ++i) {
                const glm::vec3 p = world[i];
                if (std::isnan(p.x) || std::abs(p.y) > 0.01f || std::abs(p.x) > 0.6f) continue;
                if (std::abs(double(p.z) - d) > kHalfBand) continue;
                const glm::dvec3 bent = worldFromView * glm::dvec3(b.rgba[4 * i], b.rgba[4 * i + 1], b.rgba[4 * i + 2]);
                ASSERT_TRUE(std::isfinite(bent.x) && std::isfinite(bent.y) && std::isfinite(bent.z));
                sum += std::atan2(bent.z, bent.y) * 180.0 / M_PI;
                ++count;
            }
            ASSERT_GE(count, 20u) << "band at d/R " << d;
            const double measured = sum / double(count), exact = exactTiltDegrees(d);
            std::printf(" %.1f %.2f %.2f;", d, measured, exact);
            EXPECT_NEAR(measured, exact, kToleranceDegrees) << toString(method) << " at d/R " << d;
        }
        std::printf("\n");
    }
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

// The "bent" view shows the bent normals as colour (n * 0.5 + 0.5), and the normals where
// the technique makes none.
TEST(BentNormals, BentViewShowsThem) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    wallScene(rig, kRadius);
    AOSettings s = bentSettings(AOMethod::GTAO, 32, kRadius);
    s.view = DebugView::BentNormals;
    rig.render(s);
    const BentImage b = readBent(rig);
    const FloatImage normals = rig.normals();
    const CImage frame = rig.frameImage();
    ASSERT_EQ(b.rgba.size(), std::size_t(frame.width) * std::size_t(frame.height) * 4);
    std::size_t checked = 0, tilted = 0;
    for (std::size_t i = 0; i < std::size_t(frame.width) * std::size_t(frame.height); ++i) {
        if (b.rgba[4 * i + 3] < 0.5f) continue;
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(double(frame.pixels[4 * i + c]), (double(b.rgba[4 * i + c]) * 0.5 + 0.5) * 255.0, 1.5) << i;
        ++checked;
        const glm::vec3 bent(b.rgba[4 * i], b.rgba[4 * i + 1], b.rgba[4 * i + 2]);
        const glm::vec3 n(normals.pixels[4 * i], normals.pixels[4 * i + 1], normals.pixels[4 * i + 2]);
        if (glm::dot(bent, glm::normalize(n)) < 0.99f) ++tilted;
    }
    EXPECT_GT(checked, frame.pixels.size() / 4 / 2);
    EXPECT_GT(tilted, checked / 10) << "near the crease the bent normals should differ from the normals";
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
