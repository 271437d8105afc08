#pragma once
// tradeoff.md: the run for a reader. How it was made and what the numbers mean (the reference,
// the screen-space limit, the timing, the split), the comparison with --baseline, then one
// section a table: the limit per view, the fit, each method's best setting, the target cells,
// the Pareto set, the temporal table, the fitting views, every measurement, and the edits that
// make the fitted values the code's defaults. A new table is a new section function in
// MarkdownReport.cpp, called in its place from writeTradeoffMarkdown.
//
//     writeTradeoffMarkdown(ctx, record, limit, against);   // DIR/tradeoff.md
#include <optional>

#include "Baseline.h"
#include "Prepare.h"
#include "RunRecord.h"

namespace rtgi::tradeoff {

// Writes o.out/tradeoff.md (throws Error when it cannot); prints the comparison's counts when
// there is one.
void writeTradeoffMarkdown(const RunContext& ctx, const RunRecord& record, const TestViewLimit& limit,
                           const std::optional<BaselineComparison>& against);

} // namespace rtgi::tradeoff
