#pragma once
// tradeoff.png: every setting's mean over the test views as a point (x: GPU ms a frame on a
// log scale, y: PSNR sRGB), coloured by method with a legend, the Pareto front drawn through,
// and the mean screen-space limits as dashed lines (Plot.h draws it); and
// tradeoff-plot-labels.txt, every string drawn with its box, so a test can read the plot.
//
//     writeTradeoffPlot(ctx, record, meanTestViewLimit(record.integrated.views, ctx.midRadius));
#include "Prepare.h"
#include "RunRecord.h"

namespace rtgi::tradeoff {

// Writes o.out/tradeoff.png and o.out/tradeoff-plot-labels.txt.
void writeTradeoffPlot(const RunContext& ctx, const RunRecord& record, const TestViewLimit& limit);

} // namespace rtgi::tradeoff
