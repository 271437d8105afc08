// rtgi-tradeoff: measured error versus GPU time of every AO method and setting, against
// the ray-traced reference of exactly what the GPU rendered (ViewReference.h), and against
// the screen-space limit of the same G-buffer (reference/ScreenSpaceLimit.h).
//
//     rtgi-tradeoff --out DIR [--size WxH] [--target-size WxH] [--scenes sponza,sibenik,cornell]
//                   [--views N] [--quick] [--fit-only | --integrate-only] [--cache DIR] [--threads N] ...
//
// The run, in stages, so nothing CPU-heavy runs while the GPU is timed (each stage a file,
// its inputs and outputs named there):
//  0. prepare (Prepare.h): the views file, the baseline checked, the scenes loaded;
//  1. integrate (Integrate.h): per view and radius, the G-buffer, the reference and the
//     screen-space limits (cached in --cache, default DIR/cache);
//  1b. layers (Layers.h): the limit with a second layer and a guard band, every view at r1
//     (a full run and --layers-only; DIR/layers.md); --temporal-only goes from here to stage 5
//     with each method's defaults (DIR/temporal.md);
//  2. fit (Fit.h): each method's strength and fit-grid parameters, on the fitting views only
//     (views.json "use": "fit"), maximising the PSNR sRGB of their mean squared error;
//  3. sweep (Sweep.h): every setting on every view, timed (min/median/max over --frames);
//  4. target cells (TargetCells.h): each method's best setting at --target-size on the test
//     views, r1;
//  5. temporal (Temporal.h): dB after 1, 2, 4, ... 32 still frames, test views, r1;
//  6. report: tradeoff.json (JsonReport.h), tradeoff.png (PlotReport.h), tradeoff.md
//     (MarkdownReport.h).
// Writes DIR/tradeoff.md, tradeoff.json, tradeoff.png, fitted-defaults.json, heatmaps/*.png.
// Exit codes: 0 done, 1 failure, 2 bad command line.
#include <iostream>

#include "Baseline.h"
#include "CommandLine.h"
#include "Fit.h"
#include "Format.h"
#include "Integrate.h"
#include "Layers.h"
#include "JsonReport.h"
#include "MachineLoad.h"
#include "MarkdownReport.h"
#include "PlotReport.h"
#include "Prepare.h"
#include "ProgramOptions.h"
#include "RunRecord.h"
#include "Sweep.h"
#include "TargetCells.h"
#include "Temporal.h"

using namespace rtgi::tradeoff;

namespace {

int runAll(const Options& o) {
    const RunContext ctx = prepareRun(o);
    const IntegratedViews integrated = integrateViews(ctx);
    if (o.integrateOnly) return 0;
    if (o.layersOnly || (!o.quick && !o.fitOnly && !o.temporalOnly)) writeLayerStudy(ctx, studyLayers(ctx, integrated.views));
    if (o.layersOnly) return 0;
    if (o.temporalOnly) {
        const TemporalTable table = measureTemporal(ctx, integrated.views, {}, defaultSettings(ctx));
        writeTemporalReport(ctx, table, secondsSince(ctx.start));   // the time taken after the table is made
        return 0;
    }
    const FitResult fit = fitMethods(ctx, integrated.views);
    if (o.fitOnly) {
        progress("wrote " + (o.out / "fitted-defaults.json").string() + " (copy it to docs/tradeoff/ with the code changes above)");
        return 0;
    }
    const SweepResult sweep = sweepSettings(ctx, integrated.views, fit);
    const TargetCells targetCells = measureTargetCells(ctx, integrated.targetViews, sweep.overTest);
    const TemporalTable temporal = measureTemporal(ctx, integrated.views, sweep.overTest, fit.fitted);
    const RunRecord record{integrated, fit, sweep, targetCells, temporal, secondsSince(ctx.start)};

    const auto against = writeTradeoffJson(ctx, record);
    // The screen-space limit over the test views at r1, for the plot and the tables.
    const TestViewLimit limit = meanTestViewLimit(integrated.views, ctx.midRadius);
    writeTradeoffPlot(ctx, record, limit);
    writeTradeoffMarkdown(ctx, record, limit, against);
    progress("wrote " + (o.out / "tradeoff.md").string() + ", tradeoff.json, tradeoff.png, fitted-defaults.json, heatmaps/ in " +
             fmt(record.seconds, 0) + " s");
    return 0;
}

// --compare: two finished runs, nothing rendered. The comparison goes to standard output.
int compareRuns(const Options& o) {
    const BaselineRun old = loadBaseline(o.baseline);
    const BaselineRun now = loadBaseline(o.compare);
    if (auto why = baselineMismatch(old, now.options)) throw UsageError("--baseline: " + *why + " (--compare's run)");
    std::cout << "Compared: " << now.file << (now.command.empty() ? "" : " (made by `" + now.command + "`)") << "\n\n"
              << baselineMarkdown(compareWithBaseline(old, now.measurements));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (auto exit = parse(argc, argv, options)) return *exit;
    try {
        if (!options.compare.empty()) return compareRuns(options);
        // A full run's report is committed with its timings: not started on a busy machine.
        const bool report =
            !options.quick && !options.fitOnly && !options.integrateOnly && !options.layersOnly && !options.temporalOnly;
        if (auto why = report ? rtgi::cli::busyMachine(options.allowLoad) : std::nullopt) {
            std::cerr << "rtgi-tradeoff: " << *why << "\n";
            return 1;
        }
        return runAll(options);
    } catch (const UsageError& e) {
        std::cerr << "rtgi-tradeoff: " << e.what() << " (see rtgi-tradeoff --help)\n";
        return rtgi::cli::kUsageExit;
    } catch (const std::exception& e) {
        std::cerr << "rtgi-tradeoff: " << e.what() << "\n";
        return 1;
    }
}
