#pragma once
// What the reports of a run read: the output of every stage, and the screen-space limit
// averaged over the test views that the plot and the tables both draw. A new table is an
// edit in the report that shows it; a new measurement, a field of the stage that makes it.
//
//     const RunRecord record{integrated, fit, sweep, targetCells, temporal, secondsSince(ctx.start)};
//     writeTradeoffJson(ctx, record);   // JsonReport.h; then PlotReport.h, MarkdownReport.h
#include <vector>

#include "Fit.h"
#include "Integrate.h"
#include "Sweep.h"
#include "TargetCells.h"
#include "Temporal.h"
#include "ViewData.h"

namespace rtgi::tradeoff {

struct RunRecord {
    const IntegratedViews& integrated;
    const FitResult& fit;
    const SweepResult& sweep;
    const TargetCells& targetCells;
    const TemporalTable& temporal;
    double seconds = 0;   // the run's wall time up to the reports
};

// The screen-space limit at one radius, mean over the test views (PSNRs capped).
struct TestViewLimit {
    double infDb = 0, bestDb = 0;   // T = infinity, each view's best T
    int views = 0;                  // test views with that radius (0: the means are 0)
};
TestViewLimit meanTestViewLimit(const std::vector<ViewData>& views, int radiusIndex);

} // namespace rtgi::tradeoff
