#pragma once
// Stage 1 of a run, all on the CPU before anything is timed: every view's G-buffer, reference
// and screen-space limits at the sweep's size (ViewData.h), and the references of the target
// cells at --target-size; each from the cache when it is there.
//
//     const IntegratedViews iv = integrateViews(ctx);
//     for (const ViewData& v : iv.views) ...   // fitting and test views, in scene and view order
#include <vector>

#include "Prepare.h"
#include "ViewData.h"

namespace rtgi::tradeoff {

struct IntegratedViews {
    // Every view of the chosen scenes (--fit-only: the fitting views, at the middle radius
    // and without limits), at every radius swept.
    std::vector<ViewData> views;
    std::vector<ViewData> targetViews;   // the test views at --target-size, middle radius, no limits
    double seconds = 0;                  // the stage's wall time
};

// Prints a line a view and radius, and the stage's count and time.
IntegratedViews integrateViews(const RunContext& ctx);

} // namespace rtgi::tradeoff
