// A floor point at distance d from an infinite wall, with cosine-weighted rays of length R,
// is occluded by the fraction (acos(a) - a sqrt(1 - a^2)) / pi of them, a = d/R, and by
// none from a = 1 on: cosine-weighted directions project uniformly onto the unit disk, and
// those that reach the wall are a circular segment of it. A ray from the floor climbs at
// most R, so a wall taller than R and wider than the floor strip by R either side is
// infinite for every ray the test casts.
//
// The scene is that floor and wall, seen from above and in front of the wall, looking down
// along the floor towards it, so that a screen-space method sees the wall face up to more
// than R above the floor. Floor pixels near the middle are grouped in bands of d; each
// band's mean occlusion is compared with the mean of the closed form over the same pixels
// (so a band's width adds no error). The ray-traced reference must agree within its own
// noise: that checks the geometry, the bands and the ground truth. Each registry method is
// then measured at its defaults (logged), and the ones in kProfileRequired, at the settings
// given there, must be within kProfileTolerance.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "AOTestCases.h"
#include "WallScene.h"
#include "TestScenes.h"   // wallAO: the closed form
#include "ViewReference.h"
#include "core/ImageRows.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

// The methods (by --method name) that must follow the profile within kProfileTolerance,
// each with a sample count and the parameters that make it model what the closed form does
// (rays cut off at R, occluders infinitely thick) where its defaults do not. Every registry
// method is also measured at its defaults with kSamples samples, and that error logged.
struct ProfileRequirement {
    std::string_view method;
    int samples;
    std::vector<std::pair<std::string_view, float>> parameters;
};
const std::vector<ProfileRequirement> kProfileRequired = {
    {"gtao", 256, {{"slices", 8.0f}, {"falloffRange", 0.0f}}},
    {"bitmask", 256, {{"slices", 8.0f}, {"thickness", 100.0f}}},
    {"ssrt", 64, {{"rayThickness", 100.0f}, {"maxSteps", 1024.0f}}},
};
constexpr double kProfileTolerance = 0.02;

constexpr float kRadius = 1.0f;
constexpr std::uint32_t kSize = 128;
constexpr int kSamples = 16;   // each method's sample count (AOSettings::samples)
// Frames rendered before reading back: a method that accumulates over frames settles.
constexpr int kFrames = 8;
// Bands of d: [kFirst, kLast) in steps of kBand (in units of R), past R where it is 0.
constexpr double kFirst = 0.05, kLast = 1.5, kBand = 0.05;
// Floor pixels within this of the wall's middle line (x = 0) are used.
constexpr float kHalfStrip = 0.6f;
constexpr std::size_t kMinPixelsPerBand = 20;

struct Band {
    double sum = 0, exact = 0, variance = 0;   // sums over the band's pixels
    std::size_t pixels = 0;
};

struct ProfileError {
    std::vector<Band> bands;
    double worst = 0;        // max over bands of |mean - mean of the closed form|
    double worstD = 0;       // the band's lower d
    double worstSigma = 0;   // the worst band's standard error, when stdError was given
};

// `ao` (and `stdError`) in worldPositions' pixel order.
ProfileError profileError(const std::vector<glm::vec3>& world, const std::vector<float>& ao,
                          const std::vector<float>* stdError = nullptr) {
    ProfileError e;
    e.bands.resize(std::size_t(std::lround((kLast - kFirst) / kBand)));
    for (std::size_t i = 0; i < world.size(); ++i) {
        const glm::vec3 p = world[i];
        if (std::isnan(p.x) || std::abs(p.y) > 0.01f * kRadius || std::abs(p.x) > kHalfStrip * kRadius) continue;
        const double d = double(p.z) / double(kRadius);
        if (d < kFirst || d >= kLast) continue;
        Band& b = e.bands[std::min(e.bands.size() - 1, std::size_t((d - kFirst) / kBand))];
        b.sum += double(ao[i]);
        b.exact += reference::test::wallAO(double(p.z), double(kRadius));
        if (stdError) b.variance += double((*stdError)[i]) * double((*stdError)[i]);
        ++b.pixels;
    }
    for (std::size_t k = 0; k < e.bands.size(); ++k) {
        const Band& b = e.bands[k];
        if (b.pixels == 0) continue;
        const double err = std::abs(b.sum - b.exact) / double(b.pixels);
        if (err > e.worst) {
            e.worst = err;
            e.worstD = kFirst + double(k) * kBand;
            e.worstSigma = std::sqrt(b.variance) / double(b.pixels);
        }
    }
    return e;
}

// The measured profile beside the closed form, for the log.
void printProfile(const char* name, const ProfileError& e) {
    std::printf("[ info     ] %s: d/R, mean AO, closed form:", name);
    for (std::size_t k = 0; k < e.bands.size(); k += 3) {
        const Band& b = e.bands[k];
        if (b.pixels) std::printf(" %.2f %.3f %.3f;", kFirst + double(k) * kBand, b.sum / double(b.pixels), b.exact / double(b.pixels));
    }
    std::printf("\n[ info     ] %s: max band error %.4f at d/R %.2f\n", name, e.worst, e.worstD);
}

void expectBandsFilled(const ProfileError& e) {
    for (std::size_t k = 0; k < e.bands.size(); ++k)
        EXPECT_GE(e.bands[k].pixels, kMinPixelsPerBand) << "band at d/R " << kFirst + double(k) * kBand << " has too few pixels";
}

class WallProfile : public ::testing::TestWithParam<MethodCase> {};

TEST(WallProfileReference, RayTracedReferenceFollowsTheClosedForm) {
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    wallScene(rig, kRadius);
    rig.render({.method = AOMethod::SSAO, .radius = kRadius});
    reference::ReferenceOptions o;
    o.radius = kRadius;
    const tradeoff::ViewReference v =
        tradeoff::computeViewReference(rig.device(), rig.ao(), rig.scene(), rig.camera(), int(kSize), int(kSize), o);
    EXPECT_EQ(v.stats.fallbackNormals, 0u);
    EXPECT_EQ(v.stats.depthMismatch, 0u);
    EXPECT_EQ(v.result.invalidPixels, 0u);
    // The reference counts rows upwards; worldPositions starts at the top.
    const std::vector<float> ao = flipRows(v.result.ao, int(kSize), int(kSize));
    const std::vector<float> se = flipRows(v.result.stdError, int(kSize), int(kSize));
    const ProfileError e = profileError(worldPositions(rig), ao, &se);
    expectBandsFilled(e);
    printProfile("reference", e);
    // Four standard errors of the band mean (the per-pixel error is an upper bound, and the
    // pixels' Sobol sequences are scrambled independently), and a little for the float
    // positions and the rays' origin offset.
    for (std::size_t k = 0; k < e.bands.size(); ++k) {
        const Band& b = e.bands[k];
        if (b.pixels == 0) continue;
        const double n = double(b.pixels), sigma = std::sqrt(b.variance) / n;
        EXPECT_NEAR(b.sum / n, b.exact / n, 4.0 * sigma + 1e-3) << "band at d/R " << kFirst + double(k) * kBand;
    }
    RecordProperty("max_band_error", std::to_string(e.worst));
}

// The profile error of one render of the wall scene with `settings`.
ProfileError renderedProfileError(COffscreenRenderer& rig, const AOSettings& settings) {
    wallScene(rig, kRadius);
    rig.render(settings, 0.0, kFrames);
    const FloatImage ao = rig.occlusion();
    EXPECT_EQ(ao.pixels.size(), std::size_t(kSize) * kSize) << "the occlusion buffer is not full size";
    if (ao.pixels.size() != std::size_t(kSize) * kSize) return {};
    const ProfileError e = profileError(worldPositions(rig), ao.pixels);
    expectBandsFilled(e);
    return e;
}

TEST_P(WallProfile, MethodFollowsTheClosedForm) {
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const MethodCase m = GetParam();
    const AOSettings defaults = m.applied({.samples = kSamples, .radius = kRadius});
    const ProfileError e = renderedProfileError(rig, defaults);
    printProfile((std::string(m.name) + " defaults").c_str(), e);
    RecordProperty("max_band_error_defaults", std::to_string(e.worst));
    const std::string_view method = toString(m.settings.method);
    for (const ProfileRequirement& r : kProfileRequired) {
        if (r.method != method) continue;
        AOSettings s = defaults;
        s.samples = r.samples;
        s.denoise = false;   // the technique's own profile: the spatial denoise softens the crease's peak
        std::string label = std::string(m.name) + " required, samples " + std::to_string(r.samples);
        for (const auto& [key, value] : r.parameters) {
            s.set(key, value);
            char v[32];
            std::snprintf(v, sizeof v, " %s %g", std::string(key).c_str(), double(value));
            label += v;
        }
        const ProfileError required = renderedProfileError(rig, s);
        printProfile(label.c_str(), required);
        RecordProperty("max_band_error", std::to_string(required.worst));
        EXPECT_LE(required.worst, kProfileTolerance) << label << ": the occlusion of a floor near a wall is "
                                                     << required.worst << " off the closed form at d/R " << required.worstD;
    }
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, WallProfile, ::testing::ValuesIn(methodCases()),
                         [](const auto& i) { return std::string(i.param.name); });

TEST(WallProfileList, RequiredMethodsAreRegistryMethods) {
    for (const ProfileRequirement& r : kProfileRequired) {
        EXPECT_TRUE(methodFromName(r.method)) << r.method << " is no --method name";
        for (const auto& [key, value] : r.parameters) EXPECT_TRUE(findParameter(key)) << r.method << ": no parameter " << key;
    }
}

} // namespace
} // namespace rtgi::test
