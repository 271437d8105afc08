#pragma once
// Stage 3 of a run: every setting of every method on every view, timed (min / median / max
// over --frames after --warmup), each method from its fitted values. The settings: each
// family's sample counts x the radii swept x blur or not; fp32 and half resolution at the
// middle radius only. Writes each method's best image per view as an error heat map
// (DIR/heatmaps/<scene>-v<view>-<method>.png).
//
//     const SweepResult sweep = sweepSettings(ctx, iv.views, fit);
//     bestOf(sweep.overTest, familyIndex, ctx.midRadius);   // what the target cells and temporal table use
#include <vector>

#include "Aggregate.h"
#include "Fit.h"
#include "Measurement.h"
#include "Prepare.h"
#include "ViewData.h"

namespace rtgi::tradeoff {

struct SweepResult {
    std::vector<Result> results;   // every measurement, view by view in the order of `views`
    std::vector<Agg> overTest;     // the results' means over the test views
    std::vector<Agg> overFit;      // ... over the fitting views
};

// Prints a line a view.
SweepResult sweepSettings(const RunContext& ctx, const std::vector<ViewData>& views, const FitResult& fit);

} // namespace rtgi::tradeoff
