#pragma once
// The --thesis-table report's per-pass table (Markdown), from the cells of one run and,
// when given, the same cells of an earlier run beside them:
//
//     md << passTable(now, "thesis-radius", before ? &*before : nullptr);
//
// Columns: every pass the cells measured, in the renderer's order (a pass that only one
// build has shows "—" in the other), the GPU sum of the pass medians, the wall-clock
// frame, the fetch-bound pass and `ssao / fetch`. Each time is "median (q1–q3)"; with an
// earlier run, "← was B, R" follows it, R = now / before (below 1: faster now).
#include <string>

#include "frames/PassRecord.h"

namespace rtgi::bench {

std::string passTable(const PassRecord& now, const std::string& table, const PassRecord* before);

// The median of every pass of `cell` whose name contains `part` ("composite"), summed:
// a pass fused with another keeps its name inside the fused one's.
double passMedian(const PassCell& cell, const std::string& part);

} // namespace rtgi::bench
