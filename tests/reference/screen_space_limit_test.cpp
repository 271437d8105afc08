// The screen-space limit against the full reference on analytic scenes seen through a
// perspective camera: where the G-buffer hides nothing they agree (the same rays), a
// hidden occluder makes the limit lower, hidden free space makes an infinitely thick
// height field higher than a thin one; thicknesses are ordered; the cache round-trips.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "TestPaths.h"
#include "ScreenViews.h"
#include "TestScenes.h"
#include "core/Error.h"
#include "reference/ReferenceAO.h"
#include "reference/ScreenSpaceLimit.h"

using namespace rtgi::reference;
using rtgi::reference::test::Mesh;
namespace fs = std::filesystem;

namespace {

constexpr int kSize = rtgi::reference::test::kScreenSize;
const ScreenProjection& kCamera = rtgi::reference::test::kScreenCamera;
using rtgi::reference::test::meanOver;

// What a G-buffer of `scene` holds, seen from the origin looking down -z: the first hit
// through each pixel centre, its geometric normal turned to the camera.
GBufferSamples render(const ReferenceScene& scene) {
    GBufferSamples g;
    g.width = g.height = kSize;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec2 ndc = (glm::vec2(float(x), float(y)) + 0.5f) / float(kSize) * 2.0f - 1.0f;
            const glm::vec3 dir(ndc / kCamera.scale, -1.0f);
            const auto hit = scene.intersect(glm::vec3(0), dir, 1e-3f, 1e3f);
            glm::vec3 n(0), p(0);
            if (hit) {
                p = dir * hit->t;
                n = glm::dot(hit->normal, dir) > 0.0f ? -hit->normal : hit->normal;
            }
            g.position.push_back(p);
            g.normal.push_back(n);
            g.covered.push_back(hit ? 1 : 0);
        }
    return g;
}

// The floor y = -1 (eye space) from z = -1.2 to -40, x in [-40, 40].
void addFloor(Mesh& m) { m.quad({-40, -1, -40}, {40, -1, -40}, {40, -1, -1.2f}, {-40, -1, -1.2f}); }

struct Compared {
    GBufferSamples g;
    ReferenceResult ref;
    ScreenSpaceLimit limit;
};

Compared compare(const Mesh& m, float radius, std::vector<float> thicknesses = {}) {
    const ReferenceScene scene = m.build();
    Compared c{render(scene), {}, {}};
    c.ref = rtgi::reference::test::reference256(scene, c.g, radius);
    c.limit = computeScreenSpaceLimit(c.g, kCamera, rtgi::reference::test::sameRays(c.ref, radius, std::move(thicknesses)));
    return c;
}

} // namespace

// A plane seen at grazing angles (the floor), slanted (a tilted board) and from just above it
// with rays twenty times longer than the eye's height (a floor out to the horizon, where one
// pixel spans depths without bound and rays rise above the eye): no sample of a ray from the
// plane lies behind it, so the limit is 0 like the reference.
TEST(ScreenSpaceLimit, SlantedPlanesDoNotOccludeThemselves) {
    for (int board = 0; board < 3; ++board) {
        Mesh m;
        if (board == 1) {
            m.quad({-30, -30, -2}, {30, -30, -50}, {30, 30, -50}, {-30, 30, -2});   // turned ~50 degrees about y
        } else if (board == 2) {
            m.quad({-400, -0.05f, -400}, {400, -0.05f, -400}, {400, -0.05f, -0.06f}, {-400, -0.05f, -0.06f});
        } else {
            addFloor(m);
        }
        const Compared c = compare(m, 1.0f, {0.1f, 0.4f});
        const double limit = meanOver(c.g, 0, kSize, 0, kSize, [&](std::size_t i) { return c.limit.infinite[i]; });
        const double ref = meanOver(c.g, 0, kSize, 0, kSize, [&](std::size_t i) { return c.ref.ao[i]; });
        EXPECT_LT(ref, 1e-3) << "board " << board;
        EXPECT_LT(limit, 1e-3) << "board " << board;
        float worst = 0;
        for (float v : c.limit.infinite) worst = std::max(worst, v);
        EXPECT_LT(worst, 0.02f) << "board " << board;
    }
}

// A floor meeting a wall that faces the camera: every occluder is visible, so with
// infinite thickness the limit is the reference within noise (the very same rays), where
// no ray leaves the image (the middle columns).
TEST(ScreenSpaceLimit, NothingHiddenMatchesReference) {
    Mesh m;
    addFloor(m);
    m.quad({-40, -1, -6}, {40, -1, -6}, {40, 40, -6}, {-40, 40, -6});
    const Compared c = compare(m, 1.0f);
    const int x0 = kSize / 4, x1 = 3 * kSize / 4;
    const double ref = meanOver(c.g, x0, x1, 0, kSize, [&](std::size_t i) { return c.ref.ao[i]; });
    const double diff = meanOver(c.g, x0, x1, 0, kSize, [&](std::size_t i) { return std::abs(c.limit.infinite[i] - c.ref.ao[i]); });
    EXPECT_GT(ref, 0.03);      // the corner occludes: the comparison means something
    EXPECT_LT(diff, 0.01) << "mean reference " << ref;
}

// A wall just left of the view occludes the leftmost floor pixels; the G-buffer never saw
// it, so the limit is lower there, and nowhere markedly higher than the reference.
TEST(ScreenSpaceLimit, HiddenOccluderIsMissed) {
    Mesh m;
    addFloor(m);
    m.box({-2.1f, -1, -3.4f}, {-2.0f, 3, -1.2f});   // x = -2: left of the frustum (x = -0.577 depth) up to depth 3.4
    const Compared c = compare(m, 1.0f);
    for (std::size_t i = 0; i < c.g.position.size(); ++i) {
        const glm::vec3 p = c.g.position[i];
        if (!c.g.covered[i]) continue;
        ASSERT_FALSE(p.x < -1.99f && p.z > -3.41f && p.y > -0.999f) << "the wall must not be seen";
    }
    const int columns = kSize / 8, rows = kSize / 4;   // the left edge, nearest the camera
    const double ref = meanOver(c.g, 0, columns, 0, rows, [&](std::size_t i) { return c.ref.ao[i]; });
    const double limit = meanOver(c.g, 0, columns, 0, rows, [&](std::size_t i) { return c.limit.infinite[i]; });
    EXPECT_GT(ref - limit, 0.03) << "reference " << ref << ", limit " << limit;
    const double over = meanOver(c.g, 0, kSize, 0, kSize, [&](std::size_t i) { return std::max(0.0f, c.limit.infinite[i] - c.ref.ao[i]); });
    EXPECT_LT(over, 0.005);
}

// A thin slab floating above the floor, seen from above, hides free space under it: an
// infinitely thick height field fills that space and over-occludes the floor before it,
// while a thickness below the gap misses the slab's underside and under-occludes. Neither
// is right everywhere, which is why the report picks the best T per view.
TEST(ScreenSpaceLimit, ThinOccluderBracketsTheReference) {
    Mesh m;
    addFloor(m);
    m.box({-40, -0.4f, -30}, {40, -0.35f, -5});   // 0.6 above the floor, 0.05 thick
    const Compared c = compare(m, 1.0f, {0.2f});
    const auto meanDiff = [&](const std::vector<float>& v) {
        return meanOver(c.g, 0, kSize, 0, kSize, [&](std::size_t i) { return double(v[i]) - c.ref.ao[i]; });
    };
    EXPECT_GT(meanDiff(c.limit.infinite), 0.01);
    EXPECT_LT(meanDiff(c.limit.finite[0]), -0.01);
}

// Occlusion can only grow with the thickness, and infinity bounds every layer.
TEST(ScreenSpaceLimit, ThicknessesAreOrdered) {
    Mesh m;
    addFloor(m);
    m.box({-0.5f, -1, -4}, {0.5f, 0, -3});
    const Compared c = compare(m, 1.5f, {0.1f, 0.3f, 3.0f});
    double sum[3] = {0, 0, 0};
    for (std::size_t i = 0; i < c.g.position.size(); ++i) {
        ASSERT_LE(c.limit.finite[0][i], c.limit.finite[1][i]);
        ASSERT_LE(c.limit.finite[1][i], c.limit.finite[2][i]);
        ASSERT_LE(c.limit.finite[2][i], c.limit.infinite[i]);
        for (int k = 0; k < 3; ++k) sum[k] += c.limit.finite[std::size_t(k)][i];
    }
    EXPECT_LT(sum[0], sum[2]);   // the box is 1 deep: T = 0.1 sees less of it than T = 3
}

TEST(ScreenSpaceLimit, CacheRoundTripsAndRejectsDamage) {
    const fs::path dir = rtgi::test::testOutputRoot() / "reference" / "ssl-cache";
    fs::remove_all(dir);
    Mesh m;
    addFloor(m);
    m.box({-0.5f, -1, -4}, {0.5f, 0, -3});
    const GBufferSamples g = render(m.build());
    ScreenSpaceLimitOptions o;
    o.radius = 1.0f;
    o.rays = 32;
    o.thicknesses = {0.2f};
    o.cacheDir = dir;
    const ScreenSpaceLimit first = computeScreenSpaceLimit(g, kCamera, o);
    EXPECT_FALSE(first.fromCache);
    const ScreenSpaceLimit again = computeScreenSpaceLimit(g, kCamera, o);
    EXPECT_TRUE(again.fromCache);
    EXPECT_EQ(again.infinite, first.infinite);
    EXPECT_EQ(again.finite, first.finite);
    // A flipped byte in the values fails the checksum: recomputed, same values.
    const fs::path file = dir / ("ssl-" + first.key.hex() + ".rtgissl");
    ASSERT_TRUE(fs::exists(file));
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(100);
        f.put('\x7f');
    }
    const ScreenSpaceLimit repaired = computeScreenSpaceLimit(g, kCamera, o);
    EXPECT_FALSE(repaired.fromCache);
    EXPECT_EQ(repaired.infinite, first.infinite);
    // Another thickness is another key.
    o.thicknesses = {0.3f};
    EXPECT_FALSE(computeScreenSpaceLimit(g, kCamera, o).fromCache);
}

TEST(ScreenSpaceLimit, BadInputsThrow) {
    Mesh m;
    addFloor(m);
    const GBufferSamples g = render(m.build());
    ScreenSpaceLimitOptions o;
    o.thicknesses = {0.0f};
    EXPECT_THROW(computeScreenSpaceLimit(g, kCamera, o), rtgi::Error);
    o.thicknesses = {INFINITY};
    EXPECT_THROW(computeScreenSpaceLimit(g, kCamera, o), rtgi::Error);
    o.thicknesses = {};
    o.radius = 0;
    EXPECT_THROW(computeScreenSpaceLimit(g, kCamera, o), rtgi::Error);
    o.radius = 1;
    const std::vector<std::uint16_t> wrong(3, 1);
    o.raysPerPixel = wrong;
    EXPECT_THROW(computeScreenSpaceLimit(g, kCamera, o), rtgi::Error);
}
