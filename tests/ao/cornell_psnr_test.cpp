// Every registry method against ground truth on the Cornell box: its occlusion at its
// default settings and kSamples samples, compared with the ray-traced reference of the same
// pixels (the geometric normals and eye-space positions rtgi-tradeoff uses:
// apps/tradeoff/ViewReference.h) as PSNR of linear occlusion (engine/reference/Metrics.h).
// Each sweep case has a floor a little below what it measures, so that a regression fails;
// a case without one fails and prints what it measured, so that a new method cannot go
// unmeasured.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "AOTestCases.h"
#include "CornellView.h"
#include "TestData.h"
#include "reference/Metrics.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;

// PSNR floors (dB, linear occlusion) by sweep case name (TechniqueCase::name), each 0.5 dB
// below the value measured on this view with Mesa llvmpipe, given in the comment.
const std::map<std::string, double, std::less<>> kFloors = {
    {"SSAO", 21.7},             // measured 22.21
    {"HAAONearSquare", 21.1},   // measured 21.67
    {"HAAONearRandom", 21.0},   // measured 21.57
    {"HAAOFar", 16.0},          // measured 16.59
    {"HAAOCombined", 14.2},     // measured 14.70
    {"GTAO", 24.5},             // measured 25.06
    {"Bitmask", 24.5},          // measured 25.03
    {"SSRT", 24.9},             // measured 25.49 (16 rays, 8 frames: denoised and accumulated)
    {"RTAO", 39.5},             // measured 40.04 (16 rays, 8 frames: denoised and accumulated)
    {"Hybrid", 39.3},           // measured 39.82 (16 rays, 8 frames: denoised and accumulated)
};
constexpr double kFloorMargin = 0.5;

// Raw half-resolution AO (no blur, no denoise, no history) reaches the upsample noisy, and
// the upsample then smooths over 3x3 texels instead of 2x2 (shaders/include/upsample.glsl,
// UPSAMPLE_SMOOTH). These floors sit between what each case measures with the 3x3 tent and
// with the 2x2 bilinear one (both given), so losing the wider tent fails.
struct HalfResolutionFloor {
    const char* name;   // a sweep case
    int samples;
    double floor;
};
constexpr HalfResolutionFloor kHalfResolutionRawFloors[] = {
    {"SSAO", 8, 22.1},             // measured: 3x3 tent 22.20, 2x2 bilinear 21.96
    {"HAAONearRandom", 16, 22.6},  // measured: 3x3 tent 22.90, 2x2 bilinear 22.14
};

constexpr std::uint32_t kSize = 256;
constexpr int kSamples = 16;   // each method's sample count (AOSettings::samples)
// Frames rendered before reading back: a method that accumulates over frames settles.
constexpr int kFrames = 8;

TEST(CornellPSNR, EveryMethodStaysAboveItsFloor) {
    RTGI_REQUIRE_SCENE(path, "cornell-box/CornellBox-Original.obj");
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    const auto t0 = std::chrono::steady_clock::now();
    const CornellView view = setUpCornellView(rig, path, kSize);
    const float radius = view.radius;
    const tradeoff::ViewReference& v = view.reference;
    const double referenceSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ASSERT_GT(v.stats.covered, std::size_t(kSize) * kSize / 2) << "the box should fill most of the view";
    EXPECT_EQ(v.result.invalidPixels, 0u);
    std::printf("[ info     ] reference: radius %.4f, %zu pixels, %.2f s\n", double(radius), v.stats.covered, referenceSeconds);

    for (const MethodCase& m : methodCases()) {
        const auto t = std::chrono::steady_clock::now();
        rig.render(m.applied({.samples = kSamples, .radius = radius}), 0.0, kFrames);
        const std::vector<float> ao = tradeoff::readOcclusion(rig.device(), rig.ao(), int(kSize), int(kSize));
        const reference::AoMetrics metrics = reference::compareAO(ao, v.result.ao, v.samples.covered, int(kSize), int(kSize));
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
        std::printf("[ info     ] %-16s PSNR %.2f dB linear, bias %+.4f (%.2f s)\n", m.name, metrics.psnrLinear, metrics.bias,
                    seconds);
        RecordProperty(std::string("psnr_") + m.name, std::to_string(metrics.psnrLinear));
        EXPECT_EQ(metrics.nanPixels, 0u) << m.name;
        const auto entry = kFloors.find(m.name);
        if (entry == kFloors.end()) {
            char line[160];
            std::snprintf(line, sizeof line, "{\"%s\", %.1f},  // measured %.2f", m.name,
                          std::floor((metrics.psnrLinear - kFloorMargin) * 10.0) / 10.0, metrics.psnrLinear);
            ADD_FAILURE() << m.name << " has no PSNR floor: add " << line << " to kFloors in " << __FILE__;
            continue;
        }
        EXPECT_GE(metrics.psnrLinear, entry->second) << m.name << " on the Cornell box: " << metrics.psnrLinear
                                                     << " dB linear, below its floor " << entry->second;
    }

    for (const HalfResolutionFloor& h : kHalfResolutionRawFloors) {
        const MethodCase m = methodCase(h.name);
        AOSettings raw = m.applied({.samples = h.samples, .radius = radius, .blur = false});
        raw.denoise = false;
        raw.temporal = false;
        raw.halfResolution = true;
        rig.render(raw, 0.0, kFrames);
        const std::vector<float> ao = tradeoff::readOcclusion(rig.device(), rig.ao(), int(kSize), int(kSize));
        const reference::AoMetrics metrics = reference::compareAO(ao, v.result.ao, v.samples.covered, int(kSize), int(kSize));
        std::printf("[ info     ] %-16s half resolution, raw, %d samples: PSNR %.2f dB linear\n", h.name, h.samples,
                    metrics.psnrLinear);
        EXPECT_EQ(metrics.nanPixels, 0u) << h.name;
        EXPECT_GE(metrics.psnrLinear, h.floor) << h.name << " at half resolution, raw, on the Cornell box: "
                                               << metrics.psnrLinear << " dB linear, below its floor " << h.floor;
    }
    EXPECT_EQ(rig.device().validation().count(), 0u);
}

// A floor whose case is gone (renamed, removed) would guard nothing.
TEST(CornellPSNR, EveryFloorNamesASweepCase) {
    for (const auto& [name, floor] : kFloors) {
        bool found = false;
        for (const MethodCase& m : methodCases()) found = found || name == m.name;
        EXPECT_TRUE(found) << name << " (floor " << floor << " dB) is no sweep case of the technique registry";
    }
    for (const HalfResolutionFloor& h : kHalfResolutionRawFloors) EXPECT_NO_THROW(methodCase(h.name)) << h.name;
}

} // namespace
} // namespace rtgi::test
