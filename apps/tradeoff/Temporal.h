#pragma once
// Stage 5 of a run: how each method converges on a still camera, and what it keeps while the
// camera moves. On each test view at the middle radius, each method's best setting there
// (else its fitted one) with temporal accumulation on, read after k frames of one sequence
// that starts from a rebuild, for k = 1, 2, 4, ... 64 (--quick: 1, 2, 4). A method without
// accumulation stays flat. Then the pan: the same settings over a one-second strafe at the
// demo's walking speed (kWalkExtentsPerSecond of the scene's extent a second, sideways, at
// kPanFps), from a fresh history, ending on the view and read there.
//
//     const TemporalTable t = measureTemporal(ctx, iv.views, sweep.overTest, fit.fitted);
//     t.db[familyIndex][k];   // mean PSNR sRGB over t.views test views after t.frames[k] frames
#include <vector>

#include "Aggregate.h"
#include "Prepare.h"
#include "ViewData.h"
#include "ao/AOSettings.h"

namespace rtgi::tradeoff {

inline constexpr float kWalkExtentsPerSecond = 0.15f;   // apps/demo/CApp.cpp's walk
inline constexpr int kPanFps = 60;

struct TemporalTable {
    std::vector<int> frames;               // k, the columns
    std::vector<std::vector<double>> db;   // [family][k]: mean capped PSNR sRGB (NaN without test views)
    std::vector<double> panDb;             // [family]: the same after the pan's kPanFps frames
    int views = 0;                         // the test views averaged
};

TemporalTable measureTemporal(const RunContext& ctx, const std::vector<ViewData>& views, const std::vector<Agg>& overTest,
                              const std::vector<ao::AOSettings>& fitted);

} // namespace rtgi::tradeoff
