#pragma once
// Stage 4 of a run: each method's best setting at the middle radius (over the test views, at
// the sweep's size) measured again at --target-size on each test view, to show how time and
// error move with the image size. Nothing when no target cells were asked for (--quick,
// --target-size 0).
//
//     const TargetCells cells = measureTargetCells(ctx, iv.targetViews, sweep.overTest);
#include <vector>

#include "Aggregate.h"
#include "Measurement.h"
#include "Prepare.h"
#include "ViewData.h"

namespace rtgi::tradeoff {

struct TargetCells {
    std::vector<Result> results;   // view by view, each family in registry order
};

// Prints a line a view; leaves the bench at the sweep's size.
TargetCells measureTargetCells(const RunContext& ctx, const std::vector<ViewData>& targetViews, const std::vector<Agg>& overTest);

} // namespace rtgi::tradeoff
