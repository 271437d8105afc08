// CDynamicResolution against a simulated machine: a frame costs fixed + perPixel × scale²
// ms, with a little deterministic noise, and the clock advances by each frame's time. What
// a user would see: it settles near the target within the settle time, then holds still
// (one step at a time, no sooner than holdSeconds apart), finds its way again when the
// work changes, and stays within its bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "app/CDynamicResolution.h"

namespace rtgi {
namespace {

struct Machine {
    double fixedMs = 4, fullFrameMs = 120;   // 1280x720 at scale 1 on llvmpipe, roughly
    double noise = 0.05;                     // ± this fraction, frame to frame
    std::uint32_t seed = 1;
    double frameMs(float scale) {
        seed = seed * 1664525u + 1013904223u;
        const double jitter = 1.0 + noise * (double(seed >> 8) / double(1u << 24) * 2.0 - 1.0);
        return (fixedMs + fullFrameMs * double(scale) * double(scale)) * jitter;
    }
};

struct Change {
    double at;
    float from, to;
};

// Runs `seconds` of frames; returns the scale changes, `now` advanced.
std::vector<Change> run(CDynamicResolution& dr, Machine& m, double& now, double seconds) {
    std::vector<Change> changes;
    for (const double end = now + seconds; now < end;) {
        const float before = dr.scale();
        const double ms = m.frameMs(before);
        now += ms / 1000.0;
        if (dr.frameTimed(ms, now)) changes.push_back({now, before, dr.scale()});
    }
    return changes;
}

double fps(Machine m, float scale) { return 1000.0 / ((m.fixedMs + m.fullFrameMs * double(scale) * double(scale))); }

TEST(DynamicResolution, SettlesNearTheTargetAndThenHoldsStill) {
    CDynamicResolution dr({.targetFps = 30});
    Machine m;
    double now = 0;
    run(dr, m, now, 2.5);   // the settle time, and the decision after it
    EXPECT_FALSE(dr.settling());
    EXPECT_GE(fps(m, dr.scale()), 30.0) << "scale " << dr.scale();
    // Not needlessly low: one step up would miss the target.
    EXPECT_LT(fps(m, dr.scale() + dr.options().step), 30.0 / 0.85) << "scale " << dr.scale();
    const auto later = run(dr, m, now, 20.0);
    EXPECT_LE(later.size(), 1u) << "the scale kept moving on a steady load";
}

// Much of the frame does not shrink with the scale (the present, the overlay, the upscale).
// Settled low on a machine that was busy at first, the fitted model sees that a step up
// costs less than the pixel-bound guess says, and climbs back once the machine is quiet.
TEST(DynamicResolution, ACostThatDoesNotScaleIsNotTakenForPixels) {
    CDynamicResolution dr({.targetFps = 30});
    Machine busy{.fixedMs = 28, .fullFrameMs = 180};
    double now = 0;
    run(dr, busy, now, 3.0);
    Machine quiet{.fixedMs = 14, .fullFrameMs = 90};
    run(dr, quiet, now, 12.0);
    EXPECT_GE(fps(quiet, dr.scale()), 30.0) << "scale " << dr.scale();
    EXPECT_LT(fps(quiet, dr.scale() + dr.options().step), 30.0 / 0.85) << "scale " << dr.scale() << ": one step up would still do";
}

TEST(DynamicResolution, OnceSettledItMovesOneStepAtMostEveryHoldSeconds) {
    CDynamicResolution dr({.targetFps = 30});
    Machine m{.noise = 0.35};   // a loaded machine: frame times all over the place
    double now = 0;
    run(dr, m, now, 2.0);
    const auto changes = run(dr, m, now, 30.0);
    for (std::size_t i = 0; i < changes.size(); ++i) {
        EXPECT_NEAR(std::abs(changes[i].to - changes[i].from), dr.options().step, 1e-4) << "change " << i;
        if (i) EXPECT_GE(changes[i].at - changes[i - 1].at, dr.options().holdSeconds - 1e-9) << "change " << i;
    }
}

TEST(DynamicResolution, FindsItsWayAgainWhenTheWorkChanges) {
    CDynamicResolution dr({.targetFps = 30});
    Machine m;
    double now = 0;
    run(dr, m, now, 4.0);
    const float before = dr.scale();
    m.fullFrameMs *= 3;   // a costlier method: the frame takes about three times as long
    run(dr, m, now, 2.5);
    EXPECT_LT(dr.scale(), before * 0.6f);
    EXPECT_GE(fps(m, dr.scale()), 30.0) << "scale " << dr.scale();
    m.fullFrameMs /= 3;   // and back
    run(dr, m, now, 2.5);
    EXPECT_NEAR(dr.scale(), before, dr.options().step + 1e-4);
}

TEST(DynamicResolution, StaysWithinItsBoundsOnTheGrid) {
    for (const double target : {1.0, 30.0, 10000.0}) {
        SCOPED_TRACE(target);
        CDynamicResolution dr({.targetFps = target, .minScale = 0.25f, .maxScale = 1.0f});
        Machine m;
        double now = 0;
        for (const Change& c : run(dr, m, now, 6.0)) {
            EXPECT_GE(c.to, 0.25f);
            EXPECT_LE(c.to, 1.0f);
            EXPECT_NEAR(c.to / dr.options().step, std::round(c.to / dr.options().step), 1e-3);
        }
        if (target == 1.0) EXPECT_EQ(dr.scale(), 1.0f);      // nothing to gain below full size
        if (target == 10000.0) EXPECT_EQ(dr.scale(), 0.25f); // as low as it goes
    }
}

TEST(DynamicResolution, RenderSizeRoundsEachSide) {
    CDynamicResolution dr({.startScale = 0.5f});
    EXPECT_EQ(dr.renderSize(1280, 720), (std::pair<std::uint32_t, std::uint32_t>{640, 360}));
    CDynamicResolution tiny({.minScale = 0.25f, .startScale = 0.25f});
    EXPECT_EQ(tiny.renderSize(2, 1), (std::pair<std::uint32_t, std::uint32_t>{1, 1}));
}

} // namespace
} // namespace rtgi
