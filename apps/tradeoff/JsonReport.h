#pragma once
// tradeoff.json: the whole run as data, for a later run's --baseline, for --compare and for
// anyone who wants the numbers rather than the tables: the machine and options, the split,
// the fit and the fitted defaults, every view's reference and limit, every measurement (sweep
// and target cells), the tables' rows, the temporal table, and the comparison with --baseline.
//
//     const auto against = writeTradeoffJson(ctx, record);   // DIR/tradeoff.json
//     if (against) md << baselineMarkdown(*against);
#include <optional>

#include "Baseline.h"
#include "Prepare.h"
#include "RunRecord.h"

namespace rtgi::tradeoff {

// Writes o.out/tradeoff.json (throws Error when it cannot); returns the comparison of this
// run's measurements with --baseline's (none without --baseline).
std::optional<BaselineComparison> writeTradeoffJson(const RunContext& ctx, const RunRecord& record);

} // namespace rtgi::tradeoff
