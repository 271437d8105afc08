// The screen-space limit with more than a G-buffer holds (reference/DeepScreen.h): without a
// band or a second layer it is the one-layer limit exactly; a guard band lets rays find a
// wall beside the view, a second layer the floor hidden behind a box, each closer to the
// reference and never below the one-layer limit (they only add occluders). The scenes'
// faces wind towards the camera: the layers are front faces, as a culling rasteriser draws.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ScreenViews.h"
#include "TestScenes.h"
#include "core/Error.h"
#include "reference/DeepScreen.h"
#include "reference/ReferenceAO.h"
#include "reference/ScreenSpaceLimit.h"

using namespace rtgi::reference;
using rtgi::reference::test::Mesh;

namespace {

constexpr int kSize = rtgi::reference::test::kScreenSize;
const ScreenProjection& kCamera = rtgi::reference::test::kScreenCamera;
using rtgi::reference::test::meanOver;

// The G-buffer of `scene` from the origin looking down -z: the nearest front face through
// each pixel centre (the rasteriser culls back faces).
GBufferSamples render(const ReferenceScene& scene) {
    GBufferSamples g{kSize, kSize, {}, {}, {}};
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const glm::vec2 ndc = (glm::vec2(float(x), float(y)) + 0.5f) / float(kSize) * 2.0f - 1.0f;
            const glm::vec3 dir(ndc / kCamera.scale, -1.0f);
            std::optional<ReferenceScene::Hit> hit;
            for (float tnear = 1e-3f;;) {
                hit = scene.intersect(glm::vec3(0), dir, tnear, 1e3f);
                if (!hit || glm::dot(hit->normal, dir) < 0.0f) break;
                tnear = hit->t * (1.0f + 1e-5f);
            }
            g.position.push_back(hit ? dir * hit->t : glm::vec3(0));
            g.normal.push_back(hit ? hit->normal : glm::vec3(0));
            g.covered.push_back(hit ? 1 : 0);
        }
    return g;
}

// The floor y = -1 (eye space), facing up, from z = -1.2 to -40.
void addFloor(Mesh& m) { m.quad({-40, -1, -1.2f}, {40, -1, -1.2f}, {40, -1, -40}, {-40, -1, -40}); }

struct Limits {
    GBufferSamples g;
    ReferenceResult ref;
    ScreenSpaceLimit one, deep;
};

Limits limits(const Mesh& m, float radius, float thickness, const DeepScreenOptions& d) {
    const ReferenceScene scene = m.build();
    Limits c{render(scene), {}, {}, {}};
    c.ref = rtgi::reference::test::reference256(scene, c.g, radius);
    const ScreenSpaceLimitOptions lo = rtgi::reference::test::sameRays(c.ref, radius, {thickness});
    c.one = computeScreenSpaceLimit(c.g, kCamera, lo);
    const DeepScreen deep = castDeepScreen(scene, c.g, kCamera, d);
    c.deep = computeScreenSpaceLimit(c.g, kCamera, lo, &deep);
    return c;
}

// More layers and more screen add occluders and take none away.
void expectNoneLost(const Limits& c) {
    for (std::size_t i = 0; i < c.one.finite[0].size(); ++i) {
        ASSERT_GE(c.deep.finite[0][i], c.one.finite[0][i]) << "pixel " << i;
        ASSERT_EQ(c.deep.infinite[i] >= c.one.infinite[i], true) << "pixel " << i;
    }
}

} // namespace

TEST(DeepScreen, WithoutBandOrSecondLayerIsTheOneLayerLimit) {
    Mesh m;
    addFloor(m);
    m.box({-0.5f, -1, -4}, {0.5f, -0.5f, -3});
    const Limits c = limits(m, 1.0f, 0.2f, {});
    EXPECT_EQ(c.deep.finite, c.one.finite);
    EXPECT_EQ(c.deep.infinite, c.one.infinite);
}

// A wall just left of the view, up to depth 3.4: the image never sees it, a band of 16
// pixels (the view widened by half on each side) does, and rays from the leftmost floor
// pixels find it there.
TEST(DeepScreen, GuardBandFindsTheWallBesideTheView) {
    Mesh m;
    addFloor(m);
    m.box({-2.1f, -1, -3.4f}, {-2.0f, 3, -1.2f});
    const Limits c = limits(m, 1.0f, 0.4f, {.guardBand = 16});
    expectNoneLost(c);
    const int columns = kSize / 8, rows = kSize / 4;   // the left edge, nearest the camera
    const auto mean = [&](const std::vector<float>& v) {
        return meanOver(c.g, 0, columns, 0, rows, [&](std::size_t i) { return double(v[i]); });
    };
    const double ref = mean(c.ref.ao), one = mean(c.one.finite[0]), band = mean(c.deep.finite[0]);
    std::printf("[ info     ] left edge: reference %.3f, one layer %.3f, with the band %.3f\n", ref, one, band);
    EXPECT_GT(ref - one, 0.03) << "the wall is missed without the band";
    EXPECT_LT(std::abs(ref - band), 0.5 * (ref - one)) << "the band recovers most of it";
}

// A panel stands on the floor 3 in front of the camera and hides a block 0.2 deep, 5 away.
// Rays from the floor beside the panel, just before the block, reach the block; one layer of
// thickness 0.2 sees them pass far behind the panel and calls them clear, a second layer (the
// nearest front face 0.1 behind the first: the block's) holds it, its slab the block itself.
TEST(DeepScreen, SecondLayerHoldsABlockHiddenBehindAPanel) {
    Mesh m;
    addFloor(m);
    m.quad({-0.5f, -1, -3}, {0.5f, -1, -3}, {0.5f, 0.2f, -3}, {-0.5f, 0.2f, -3});   // facing the camera
    m.box({-0.6f, -1, -5.2f}, {0.6f, 0.2f, -5});                                     // hidden behind it
    const Limits c = limits(m, 1.0f, 0.2f, {.secondLayer = true, .minSeparation = 0.1f});
    expectNoneLost(c);
    for (std::size_t i = 0; i < c.g.position.size(); ++i)
        if (c.g.covered[i]) {
            ASSERT_FALSE(c.g.position[i].z < -4.999f && c.g.position[i].z > -5.201f && c.g.position[i].y > -0.999f &&
                         std::abs(c.g.position[i].x) < 0.6f)
                << "the block is seen";
        }
    double ref = 0, one = 0, two = 0;
    int n = 0;
    for (std::size_t i = 0; i < c.g.position.size(); ++i) {
        const glm::vec3 p = c.g.position[i];
        if (c.g.covered[i] && std::abs(p.y + 1.0f) < 1e-3f && p.z < -4.5f && p.z > -5.0f && std::abs(p.x) > 0.6f && std::abs(p.x) < 1.2f)
            ref += c.ref.ao[i], one += c.one.finite[0][i], two += c.deep.finite[0][i], ++n;
    }
    ASSERT_GE(n, 8) << "the camera sees the floor beside the block";
    ref /= n, one /= n, two /= n;
    std::printf("[ info     ] floor beside the block (%d pixels): reference %.3f, one layer %.3f, two layers %.3f\n", n, ref,
                one, two);
    EXPECT_GT(ref - one, 0.03) << "one layer misses the hidden block";
    EXPECT_LT(std::abs(ref - two), 0.5 * (ref - one)) << "the second layer recovers most of it";
}

TEST(DeepScreen, BadInputsThrow) {
    Mesh m;
    addFloor(m);
    const ReferenceScene scene = m.build();
    const GBufferSamples g = render(scene);
    EXPECT_THROW(castDeepScreen(scene, g, kCamera, {.guardBand = -1}), rtgi::Error);
    EXPECT_THROW(castDeepScreen(scene, g, kCamera, {.secondLayer = true, .minSeparation = NAN}), rtgi::Error);
    ScreenSpaceLimitOptions o;
    DeepScreen wrong = castDeepScreen(scene, g, kCamera, {.guardBand = 4});
    wrong.guardBand = 5;   // the layers no longer the image's size with its band
    EXPECT_THROW(computeScreenSpaceLimit(g, kCamera, o, &wrong), rtgi::Error);
}
