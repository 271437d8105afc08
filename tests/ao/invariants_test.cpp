// Invariants of ambient occlusion that hold whatever the picture: an unoccluded plane has
// none, an inside corner has clearly more than an open face, and more samples converge.
// Plus GPU timer queries per pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "AOTestCases.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;


class AOInvariants : public ::testing::TestWithParam<MethodCase> {
protected:
    static void SetUpTestSuite() { rig_ = new TestRenderer("gl", 96, 96); }
    static void TearDownTestSuite() {
        delete rig_;
        rig_ = nullptr;
    }
    void TearDown() override {
        if (*rig_) {
            EXPECT_EQ((*rig_)->device().validation().count(), 0u);
        }
    }
    AOSettings settings(int samples = 16) const {
        return GetParam().applied({.samples = samples, .radius = 0.5f});
    }
    static TestRenderer* rig_;
};
TestRenderer* AOInvariants::rig_ = nullptr;

// A plane 20 km across, seen from heights 0.05 to 200 at every 5 degrees of pitch from
// grazing (5 degrees below the horizon: the plane's pixels there are seen at 85 degrees
// and more from its normal, out to 89.99 at the horizon) to straight down. The invariant
// is on the maximum over every covered pixel (no percentile): a flat plane cannot
// occlude itself anywhere, and a single pixel above 0.01 is the self-occlusion artefact
// the shaders are written to avoid.
TEST_P(AOInvariants, UnoccludedPlaneShowsNoOcclusionAtAnyDistanceOrAngle) {
    RTGI_REQUIRE_RENDERER(*rig_);
    (*rig_)->resetScene();
    (*rig_)->add(makePlane(2e4f, 2e4f, 8));
    std::vector<float> pitches;   // degrees; -89, not -90, where the yaw is still defined
    for (int p = 5; p < 90; p += 5) pitches.push_back(-float(p));
    pitches.push_back(-89.0f);
    float worstOfAll = 0.0f;
    for (const bool fp32 : {false, true})
        for (const float height : {0.05f, 2.0f, 20.0f, 200.0f})
            for (const float pitch : pitches) {
                (*rig_)->camera().setPerspective(glm::radians(60.0f), height * 0.01f, 3e4f);
                (*rig_)->camera().setPosition({0.0f, height, 0.0f});
                (*rig_)->camera().setYawPitch(glm::radians(30.0f), glm::radians(pitch));
                AOSettings s = settings();
                s.fp32 = fp32;
                (*rig_)->render(s);
                const std::vector<float> a = (*rig_)->occlusion().pixels, d = (*rig_)->depth().pixels;
                float worst = 0.0f;
                std::size_t covered = 0, at = 0;
                for (std::size_t i = 0; i < a.size(); ++i) {
                    if (!(d[i] > 0.0f)) continue;
                    ++covered;
                    if (a[i] > worst) worst = a[i], at = i;
                }
                worstOfAll = std::max(worstOfAll, worst);
                ASSERT_GT(covered, a.size() / 4) << "the plane should fill much of the view";
                EXPECT_LE(worst, 0.01f) << GetParam().name << (fp32 ? " fp32" : " fp16") << " height " << height
                                        << " pitch " << pitch << ": max occlusion " << worst << " at pixel ("
                                        << at % (*rig_)->width() << ", " << at / (*rig_)->width() << "), depth " << d[at];
            }
    RecordProperty("max_occlusion", std::to_string(worstOfAll));
    std::printf("[ info     ] %s: max occlusion over all views %.5f\n", GetParam().name, double(worstOfAll));
}

// A room's corner: floor y = 0, walls x = 0 and z = 0, all 10 x 10, seen from the room.
void cornerScene(COffscreenRenderer& rig) {
    rig.resetScene();
    rig.add(makePlane(10, 10, 1), {5, 0, 5});
    rig.add(makePlane(10, 10, 1), {0, 5, 5}, rotationZ(-90.0f));   // normal +x
    rig.add(makePlane(10, 10, 1), {5, 5, 0}, rotationX(90.0f));    // normal +z
    rig.camera().setPerspective(glm::radians(60.0f), 0.05f, 100.0f);
    rig.camera().lookAt({3.2f, 2.4f, 3.2f}, {0.8f, 0.3f, 0.8f});
}

// Mean occlusion within `cornerWithin` of the point where cornerScene's three faces meet,
// and on the floor beyond `openBeyond` from both walls, with their pixel counts.
struct CornerMeans {
    double corner = 0, open = 0;
    std::size_t cornerPixels = 0, openPixels = 0;
};
CornerMeans cornerMeans(const std::vector<float>& a, const std::vector<glm::vec3>& p, float cornerWithin, float openBeyond) {
    CornerMeans m;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const glm::vec3 q = p[i];
        if (std::isnan(q.x)) continue;
        if (glm::length(q) < cornerWithin) m.corner += a[i], ++m.cornerPixels;
        if (std::abs(q.y) < 1e-3f && q.x > openBeyond && q.z > openBeyond) m.open += a[i], ++m.openPixels;
    }
    m.corner /= double(std::max<std::size_t>(m.cornerPixels, 1));
    m.open /= double(std::max<std::size_t>(m.openPixels, 1));
    return m;
}

// SSAO's variants (camera mode, depth MIP chain) against cornerScene: the corner found,
// the open floor left alone.
void expectCornerFoundOpenFloorClear(const CornerMeans& m, std::size_t minCorner, std::size_t minOpen, const char* what) {
    EXPECT_GT(m.cornerPixels, minCorner) << what;
    EXPECT_GT(m.openPixels, minOpen) << what;
    EXPECT_GT(m.corner, 0.1) << what << ": corner mean " << m.corner << ", open " << m.open;
    EXPECT_LE(m.open, 0.02) << what << ": corner mean " << m.corner << ", open " << m.open;
    std::printf("[ info     ] %s: corner mean %.4f (%zu px), open floor mean %.5f (%zu px)\n", what, m.corner, m.cornerPixels,
                m.open, m.openPixels);
}

TEST_P(AOInvariants, InsideCornerIsClearlyDarkerThanAnOpenFace) {
    RTGI_REQUIRE_RENDERER(*rig_);
    cornerScene(**rig_);
    // At HAAO far's fitted epsilon (0.005) an open floor reads 0.066 (its coarse buffer's
    // small contributions all count); the invariant is held at the thesis's 0.05, and the
    // fitted default's cost is in docs/tradeoff.
    AOSettings s = settings(64);
    s.set("epsilon", 0.05f);
    (*rig_)->render(s);
    // Within 0.7 radii of the point where the three faces meet; the floor more than three
    // radii from either wall.
    const CornerMeans m = cornerMeans((*rig_)->occlusion().pixels, worldPositions(**rig_), 0.35f, 1.5f);
    const std::size_t corner = m.cornerPixels, open = m.openPixels;
    ASSERT_GT(corner, 20u);
    ASSERT_GT(open, 200u);
    const double cornerMean = m.corner, openMean = m.open;
    EXPECT_GT(cornerMean, 0.1) << GetParam().name << ": corner mean " << cornerMean << ", open " << openMean;
    EXPECT_GT(cornerMean, 3.0 * openMean) << GetParam().name << ": corner mean " << cornerMean << ", open " << openMean;
    EXPECT_LE(openMean, 0.02) << GetParam().name;
    std::printf("[ info     ] %s: corner mean %.4f (%zu px), open floor mean %.5f (%zu px)\n", GetParam().name, cornerMean,
                corner, openMean, open);
}

TEST_P(AOInvariants, StrengthScalesTheOcclusion) {
    // strength multiplies the occlusion before it is clamped to [0, 1]: half the strength,
    // half the occlusion, pixel by pixel (the AO of one frame: no denoise, no accumulation).
    RTGI_REQUIRE_RENDERER(*rig_);
    cornerScene(**rig_);
    AOSettings s = settings(32);
    s.denoise = false;
    s.temporal = false;
    (*rig_)->render(s);
    const std::vector<float> full = (*rig_)->occlusion().pixels;
    s.strength = 0.5f;
    (*rig_)->render(s);
    const std::vector<float> half = (*rig_)->occlusion().pixels;
    ASSERT_EQ(full.size(), half.size());
    double worst = 0;
    std::size_t checked = 0;
    for (std::size_t i = 0; i < full.size(); ++i) {
        if (!(full[i] > 0.05f) || full[i] >= 1.0f) continue;   // unoccluded, or clamped at full strength
        worst = std::max(worst, std::abs(double(half[i]) - 0.5 * full[i]));
        ++checked;
    }
    EXPECT_GT(checked, 100u) << GetParam().name << ": the corner must be occluded";
    EXPECT_LT(worst, 2e-3) << GetParam().name << ": fp16 AO, a few 1e-4";
}

// SSAO's shader is built per camera mode (ORTHO, include/ssaosamples.glsl) and picked per
// frame: an orthographic view of the corner still finds it and leaves the open floor
// alone, and going back to the perspective camera gives back the perspective picture.
TEST(SSAOCameraModes, OrthographicViewFindsTheCornerAndPerspectiveComesBack) {
    TestRenderer rig("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(rig);
    cornerScene(*rig);
    const AOSettings s{.method = AOMethod::SSAO, .samples = 32, .radius = 0.5f};
    rig->render(s);
    const std::vector<float> before = rig->occlusion().pixels;
    rig->camera().setOrtho(5.0f, 0.05f, 100.0f);
    rig->render(s);
    // World positions under the orthographic projection (worldPositions is perspective's).
    const std::vector<float> d = rig->depth().pixels;
    const glm::mat4 proj = rig->camera().projection(1.0f);
    const glm::dmat4 inv = glm::inverse(rig->camera().viewDouble());
    std::vector<glm::vec3> p(d.size(), glm::vec3(NAN));
    for (std::size_t i = 0; i < d.size(); ++i) {
        if (!(d[i] > 0.0f)) continue;
        const std::size_t x = i % 96, y = i / 96;   // rows top first
        const double nx = (double(x) + 0.5) / 96.0 * 2.0 - 1.0, ny = (double(95 - y) + 0.5) / 96.0 * 2.0 - 1.0;
        p[i] = glm::vec3(inv * glm::dvec4(nx / proj[0][0], ny / proj[1][1], -double(d[i]), 1.0));
    }
    expectCornerFoundOpenFloorClear(cornerMeans(rig->occlusion().pixels, p, 0.35f, 1.5f), 10, 100, "ortho SSAO");
    cornerScene(*rig);
    rig->render(s);
    EXPECT_EQ(rig->occlusion().pixels, before);
    EXPECT_EQ(rig->device().validation().count(), 0u);
}

// SSAO's depthMip option (far samples read a coarser depth level): at a radius that
// reaches past 16 pixels the picture changes, and it still finds the corner and leaves
// the open floor alone.
TEST(SSAODepthMip, CoarseLevelsStillFindTheCornerAndLeaveTheOpenFloor) {
    TestRenderer rig("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(rig);
    cornerScene(*rig);
    AOSettings s{.method = AOMethod::SSAO, .samples = 32, .radius = 1.0f};
    rig->render(s);
    const std::vector<float> off = rig->occlusion().pixels;
    s.set("depthMip", 1.0f);
    rig->render(s);
    const std::vector<float> a = rig->occlusion().pixels;
    EXPECT_NE(a, off) << "depthMip changed nothing: the chain is not read";
    // The floor 1.5 radii from the walls.
    expectCornerFoundOpenFloorClear(cornerMeans(a, worldPositions(*rig), 0.7f, 1.5f), 20, 50, "SSAO depthMip");
    EXPECT_EQ(rig->device().validation().count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, AOInvariants, ::testing::ValuesIn(methodCases()),
                         [](const auto& i) { return std::string(i.param.name); });

// Doubling the samples brings each estimate closer to the 256-sample one (mean absolute
// difference over covered pixels, strictly decreasing for n = 8, 16, 32, 64). For the
// methods that sample: SSAO (kernel prefixes of one Halton sequence) and HAAO near with
// the random neighbourhood (a spiral of n pixels within r_far).
class AOConvergence : public ::testing::TestWithParam<MethodCase> {};

TEST_P(AOConvergence, DoublingSamplesApproachesTheHighSampleResult) {
    TestRenderer made("gl", 96, 96);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    cornerScene(rig);
    rig.add(makeSphere(0.5f, 24, 12), {1.4f, 0.5f, 1.0f});
    rig.add(makeBox({0.6f, 0.6f, 0.6f}), {0.9f, 0.3f, 2.0f});
    auto run = [&](int n) {
        rig.render(GetParam().applied({.samples = n, .radius = 0.5f}));
        return rig.occlusion().pixels;
    };
    const std::vector<float> ref = run(256), d = rig.depth().pixels;
    double previous = 1e9;
    std::string trail;
    for (int n : {8, 16, 32, 64}) {
        const std::vector<float> a = run(n);
        double sum = 0;
        std::size_t count = 0;
        for (std::size_t i = 0; i < a.size(); ++i)
            if (d[i] > 0.0f) sum += std::abs(double(a[i]) - double(ref[i])), ++count;
        const double err = sum / double(count);
        trail += " n=" + std::to_string(n) + ": " + std::to_string(err);
        EXPECT_LT(err, previous) << GetParam().name << trail;
        previous = err;
    }
    RecordProperty("errors", trail);
    std::printf("[ info     ] %s: mean |AO_n - AO_256|%s\n", GetParam().name, trail.c_str());
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(SamplingMethods, AOConvergence,
                         ::testing::Values(methodCase("SSAO"), methodCase("HAAONearRandom")),
                         [](const auto& i) { return std::string(i.param.name); });

// GL timer queries: after a few frames every executed pass has a time, named, >= 0.
TEST(AOTiming, TimerQueriesGivePerPassTimes) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    cornerScene(rig);
    for (const AOSettings& s : {AOSettings{.method = AOMethod::SSAO, .blur = true},
                                AOSettings{.method = AOMethod::HAAOCombined}, AOSettings{.method = AOMethod::None}}) {
        rig.render(s, 0.0, 5);
        const auto& times = rig.ao().passTimesMs();
        ASSERT_FALSE(times.empty()) << toString(s.method);
        std::vector<std::string> names;
        for (const auto& t : times) {
            EXPECT_FALSE(t.pass.empty());
            EXPECT_TRUE(std::isfinite(t.ms) && t.ms >= 0.0) << t.pass << ": " << t.ms;
            names.push_back(t.pass);
        }
        EXPECT_EQ(names, rig.ao().executedPasses()) << toString(s.method);
    }
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
