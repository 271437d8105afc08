#include "PlotReport.h"

#include <fstream>
#include <string>
#include <vector>

#include "Format.h"
#include "Plot.h"
#include "core/CResourceManager.h"
#include "reference/HeatMap.h"

namespace rtgi::tradeoff {

void writeTradeoffPlot(const RunContext& ctx, const RunRecord& record, const TestViewLimit& limit) {
    const Options& o = ctx.options;
    const std::string mid = std::to_string(ctx.midRadius);
    PlotSpec spec;
    spec.title = "AO error against GPU time: mean over the " + std::to_string(limit.views) + " test views, " + std::to_string(o.width) + "x" +
                 std::to_string(o.height);
    spec.xLabel = "GPU time a frame, all passes (ms, log scale)";
    spec.yLabel = "PSNR of sRGB visibility against the reference (dB)";
    for (const Family& f : ctx.families) spec.series.push_back(f.key);
    if (limit.views) {
        spec.lines.push_back({limit.bestDb, "screen-space limit, best T (r" + mid + "): " + fmt(limit.bestDb, 1) + " dB"});
        spec.lines.push_back({limit.infDb, "screen-space limit, T = inf (r" + mid + "): " + fmt(limit.infDb, 1) + " dB"});
    }
    spec.font = CResourceManager().resolve(ResourceKind::Font, "DejaVuSans.ttf");
    std::vector<PlotPoint> pts;
    for (const Agg& a : record.sweep.overTest) pts.push_back({a.ms, a.psnr, int(a.familyIndex), a.pareto});
    const PlotImage plot = drawScatter(pts, spec);
    reference::writeImage8(o.out / "tradeoff.png", plot.rgb, plot.width, plot.height, 3);
    std::ofstream labels(o.out / "tradeoff-plot-labels.txt");
    for (const PlotText& t : plot.texts) labels << t.x << " " << t.y << " " << t.width << " " << t.height << " " << t.text << "\n";
}

} // namespace rtgi::tradeoff
