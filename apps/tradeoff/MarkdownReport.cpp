#include "MarkdownReport.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "Format.h"
#include "MachineLoad.h"
#include "Plot.h"
#include "core/Error.h"
#include "core/Numbers.h"

namespace rtgi::tradeoff {
namespace {

// A fit grid as the fit table shows it: "{0.5, 1, 2}" (%g: no trailing zeros).
std::string gridText(const std::vector<float>& g) {
    std::string s = "{";
    for (std::size_t i = 0; i < g.size(); ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", double(g[i]));
        s += (i ? ", " : "") + std::string(buf);
    }
    return s + "}";
}

// How the run was made and what its numbers mean; the split and the fitting views.
void preamble(std::ostream& md, const RunContext& ctx, const RunRecord& record) {
    const Options& o = ctx.options;
    const double seconds = record.seconds, integrateSeconds = record.integrated.seconds;
    const std::vector<float>& fractions = ctx.set.radiusFractions;
    md << "# AO speed and accuracy\n\n";
    md << "Produced by `" << o.command << "` in " << fmt(seconds / 60.0, 1) << " minutes (" << fmt(integrateSeconds / 60.0, 1)
       << " of them integrating references and limits, before any timing) on " << cpuModel() << " (" << std::thread::hardware_concurrency()
       << " hardware threads), " << ctx.renderer << ", " << o.width << "x" << o.height << "; load average (1/5/15 min) "
       << ctx.loadAtStart << " at the start, " << cli::loadAverageText() << " at the end.\n\n";
    md << "Reference: ray-traced AO of the same eye-space triangles, pixels and geometric normals as the GPU frame (cosine-weighted rays "
       << "of length = AO radius, " << o.minRays << " to " << o.maxRays << " rays a pixel, target standard error " << o.targetError
       << "). Screen-space limit (engine/reference/ScreenSpaceLimit.h): the very same rays marched at pixel resolution against the "
       << "G-buffer's depth as a height field of thickness T (the first " << (o.limitRays > 0 ? std::to_string(o.limitRays) : std::string("all"))
       << " of each pixel's rays; fewer rays than the reference add their own noise, a floor under the limit's error), T = infinity and T = {";
    for (std::size_t i = 0; i < kThicknessFactors.size(); ++i) md << (i ? ", " : "") << fmt(kThicknessFactors[i], 1);
    md << "} x radius (the best per view is reported), depth bias half a pixel: what no screen-space method can recover is the limit's "
       << "error against the reference; a method's own error is its error against the limit (`vs limit`).\n\n";
    md << "GPU time: median (min–max) over " << o.frames << " frames (after " << o.warmup << " warm-up frames) of the sum of the timer "
       << "queries of every pass; `AO ms` is every pass but the G-buffer and the composite (the technique's, the blur, any denoise). "
       << "Timing runs after every reference and limit is integrated, with no reference thread alive. Radii: ";
    for (std::size_t i = 0; i < fractions.size(); ++i) md << (i ? ", " : "") << "r" << i << " = " << fractions[i];
    md << " of each scene's bounding-box diagonal. Metrics as engine/reference/Metrics.h (PSNR sRGB: of sRGB-encoded visibility, "
       << "XeGTAO's protocol; bias > 0 over-occludes).\n\n";
    md << "**Split.** " << ctx.set.splitReason << " Fitting views here: ";
    bool first = true;
    for (const ViewData& v : record.integrated.views)
        if (v.fit) md << (first ? "" : ", ") << ctx.scenes[v.scene].def.name << " " << v.view, first = false;
    md << ". Every table below is over the test views unless it says otherwise.\n\n";
}

// How every PSNR moved against --baseline's run (Baseline.h), and its counts on standard error.
void baselineSection(std::ostream& md, const BaselineComparison& against) {
    md << baselineMarkdown(against);
    progress("against " + against.file + ": " + std::to_string(against.matched) + " measurements in both, " +
             std::to_string(against.loss) + " worse by more than " + fmt(BaselineComparison::kSmallLossDb) + " dB, " +
             std::to_string(against.smallLoss) + " by less");
}

// What no screen-space method can recover, view by view and radius by radius.
void limitPerView(std::ostream& md, const RunContext& ctx, const std::vector<ViewData>& views) {
    md << "## Screen-space limit per view\n\n";
    md << "| scene | view | use | radius | limit dB (T∞ / best T) | best T (x radius) |\n|---|---|---|---|---|---|\n";
    for (const ViewData& v : views)
        for (const auto& [ri, rd] : v.radius)
            md << "| " << ctx.scenes[v.scene].def.name << " | " << v.view << " | " << (v.fit ? "fit" : "test") << " | r" << ri << " | "
               << fmt(capped(rd.limitInfDb)) << " / " << fmt(capped(rd.bestDb())) << " | " << fmt(kThicknessFactors[rd.bestT], 1) << " |\n";
}

// What each method's free parameters were searched over and what the fit chose.
void fitTable(std::ostream& md, const RunContext& ctx, const FitResult& fit) {
    const std::vector<Family>& fams = ctx.families;
    const int midRadius = ctx.midRadius;
    md << "\n## Fit of each method's free parameters\n\n";
    md << "Fitted on the " << fit.fitViews.size() << " fitting views at radius r" << midRadius << ", without blur, fp16, full resolution, by "
       << "exhaustive grid search maximising the PSNR sRGB of the fitting views' mean squared error (a mean of their dB would be ruled by the views with least occlusion); then held fixed for every other setting, view and scene. "
       << "The fitted values are each method's defaults (fitted-defaults.json; see the last section).\n\n";
    md << "| method | samples | searched | fitted | PSNR sRGB of the fitting views' mean MSE |\n|---|---|---|---|---|\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Family& f = fams[fi];
        std::string searched = "strength " + gridText(f.strengthGrid), got = "strength " + fmt(fit.fitted[fi].strength, 4);
        for (std::size_t p = 0; p < f.fitted.size(); ++p) {
            const std::string key(f.fitted[p]->key);
            searched += " x " + key + " " + gridText(f.grids[p]);
            got += ", " + key + " " + fmt(fit.fitted[fi].parameter(key), 4);
        }
        md << "| " << f.key << " | " << f.samples[f.samples.size() / 2] << " | " << searched << " | " << got << " | " << fmt(fit.fitDb[fi]) << " |\n";
    }
}

// Each method's best row of `a`; `over` names the views in the views column ("test", "fit").
void bestTable(std::ostream& md, const std::vector<Family>& fams, const std::vector<Agg>& a, const char* over) {
    md << "| method | best setting | views | ms (min–max) | AO ms | PSNR sRGB | limit dB (T∞ / best T) | method vs limit dB | PSNR linear | MAE | RMSE | bias | SSIM |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Agg* b = bestOf(a, fi);
        if (!b) continue;
        md << "| " << b->family << " | " << b->settings << " | " << b->n << " " << over << " | " << fmt(b->ms) << " (" << fmt(b->msMin) << "–"
           << fmt(b->msMax) << ") | " << fmt(b->aoMs) << " | " << fmt(b->psnr) << " | " << fmt(b->limitInf) << " / " << fmt(b->limitBest)
           << " | " << fmt(b->vsLimit) << " | " << fmt(b->psnrLin) << " | " << fmt(b->mae, 4) << " | " << fmt(b->rmse, 4) << " | "
           << fmt(b->bias, 4) << " | " << fmt(b->ssim, 3) << " |\n";
    }
}

// Each method's best setting over the test views, with the plot's key (colours, limit lines).
void bestSettings(std::ostream& md, const RunContext& ctx, const std::vector<Agg>& agg, const TestViewLimit& limit) {
    const std::vector<Family>& fams = ctx.families;
    const int midRadius = ctx.midRadius;
    const double limitBestMean = limit.bestDb, limitInfMean = limit.infDb;
    md << "\n## Per method: best setting (mean over the test views)\n\n";
    md << "tradeoff.png plots every setting's mean over the test views: x = GPU ms a frame (log scale), y = PSNR sRGB (dB); its legend "
       << "names each method's colour (";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) md << (fi ? ", " : "") << fams[fi].key << " " << kSeriesColourNames[fi % kSeriesColourNames.size()];
    md << "); the black line and rings mark the Pareto front; the dashed lines the mean screen-space limit at r"
       << midRadius << " (best T " << fmt(limitBestMean) << " dB, T = inf " << fmt(limitInfMean) << " dB). Limit dB is the mean over the same "
       << "views at the setting's radius.\n\n";
    bestTable(md, fams, agg, "test");
}

// The target cells: time and error at --target-size, view by view.
void targetCells(std::ostream& md, const RunContext& ctx, const std::vector<Result>& targetResults) {
    const Options& o = ctx.options;
    const int midRadius = ctx.midRadius;
    md << "\n## Target cells: each method's best r" << midRadius << " setting at " << o.targetWidth << "x" << o.targetHeight << " (test views)\n\n";
    md << "The screen-space limit is integrated at the sweep's size only (its cost grows with the cube of the image side); "
       << "compare with the sweep's tables.\n\n";
    md << "| scene | view | method | settings | ms (min–max) | AO ms | PSNR sRGB | PSNR linear | SSIM |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : targetResults)
        md << "| " << r.scene << " | " << r.view << " | " << r.family << " | " << r.settings << " | " << r.t.ms.text() << " | "
           << fmt(r.t.aoMs.median) << " | " << fmt(r.m.psnrSrgbVisibility) << " | " << fmt(r.m.psnrLinear) << " | " << fmt(r.m.ssim, 3) << " |\n";
}

// The rows on the Pareto front, fastest first.
void paretoSet(std::ostream& md, const std::vector<Agg>& agg) {
    md << "\n## Pareto set (mean over the test views; nothing else is both faster and at least as accurate)\n\n";
    md << "| method | setting | ms (min–max) | AO ms | PSNR sRGB | method vs limit dB | PSNR linear | SSIM |\n|---|---|---|---|---|---|---|---|\n";
    std::vector<const Agg*> front;
    for (const Agg& a : agg)
        if (a.pareto) front.push_back(&a);
    std::sort(front.begin(), front.end(), [](const Agg* a, const Agg* b) { return a->ms < b->ms; });
    for (const Agg* a : front)
        md << "| " << a->family << " | " << a->settings << " | " << fmt(a->ms) << " (" << fmt(a->msMin) << "–" << fmt(a->msMax) << ") | "
           << fmt(a->aoMs) << " | " << fmt(a->psnr) << " | " << fmt(a->vsLimit) << " | " << fmt(a->psnrLin) << " | " << fmt(a->ssim, 3) << " |\n";
}

// Mean PSNR after k still frames, a column each k.
void temporalTable(std::ostream& md, const RunContext& ctx, const TemporalTable& temporal) {
    const std::vector<Family>& fams = ctx.families;
    const int midRadius = ctx.midRadius;
    const std::vector<int>& temporalFrames = temporal.frames;
    md << "\n## Temporal: PSNR sRGB after k still frames (test views, r" << midRadius << ", each method's best r" << midRadius << " setting)\n\n";
    md << "A still camera; the occlusion read after k frames of one sequence that starts from a rebuild. A method without temporal "
       << "accumulation stays flat. The last column: a moving camera, read on the view after a one-second sideways strafe at the "
       << "demo's walking speed (" << fmt(kWalkExtentsPerSecond, 2) << " of the scene's extent a second, " << kPanFps
       << " frames) that ends there, from a fresh history.\n\n| method |";
    for (int k : temporalFrames) md << " k = " << k << " |";
    md << " after the pan |\n|---|";
    for (std::size_t k = 0; k <= temporalFrames.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        md << "| " << fams[fi].key << " |";
        for (double d : temporal.db[fi]) md << " " << fmt(d) << " |";
        md << " " << fmt(temporal.panDb[fi]) << " |\n";
    }
}

// The best table again over the fitting views, apart: the fit saw them, so they flatter it.
void fittingViews(std::ostream& md, const RunContext& ctx, const std::vector<Agg>& overFit) {
    md << "\n## Fitting views (listed apart: the fit saw them)\n\n";
    bestTable(md, ctx.families, overFit, "fit");
}

// Every result of the sweep, fitting views included, in the order measured.
void everyMeasurement(std::ostream& md, const std::vector<Result>& results) {
    md << "\n## Every measurement\n\n";
    md << "| scene | view | use | method | settings | ms (min–max) | AO ms | PSNR sRGB | vs limit dB | PSNR linear | MAE | RMSE | bias | SSIM | "
          "rays to the BVH |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : results)
        md << "| " << r.scene << " | " << r.view << " | " << (r.fit ? "fit" : "test") << " | " << r.family << " | " << r.settings << " (radius "
           << fmt(r.config.s.radius, 3) << ") | " << r.t.ms.text() << " | " << fmt(r.t.aoMs.median) << " | " << fmt(r.m.psnrSrgbVisibility) << " | "
           << fmt(r.vsLimitDb) << " | " << fmt(r.m.psnrLinear) << " | " << fmt(r.m.mae, 4) << " | " << fmt(r.m.rmse, 4) << " | "
           << fmt(r.m.bias, 4) << " | " << fmt(r.m.ssim, 3) << " | "
           << (std::isnan(r.bvhRayShare) ? std::string("—") : fmt(100.0 * r.bvhRayShare, 1) + " %") << " |\n";
}

// Where fitted-defaults.json goes, and the code edits that make it the defaults.
void fittedValues(std::ostream& md, const std::vector<std::string>& changes) {
    md << "\n## Fitted values into the code\n\n";
    md << "This run wrote fitted-defaults.json. Copy it to docs/tradeoff/fitted-defaults.json; tests/tradeoff "
       << "(TradeoffFittedDefaults) then fails until the code holds it. ";
    if (changes.empty()) {
        md << "The code already holds these values.\n";
    } else {
        md << "The edits it asks for:\n\n";
        for (const std::string& c : changes) md << "- " << c << "\n";
    }
}

} // namespace

void writeTradeoffMarkdown(const RunContext& ctx, const RunRecord& record, const TestViewLimit& limit,
                           const std::optional<BaselineComparison>& against) {
    const Options& o = ctx.options;
    std::ostringstream md;
    preamble(md, ctx, record);
    if (against) baselineSection(md, *against);
    limitPerView(md, ctx, record.integrated.views);
    fitTable(md, ctx, record.fit);
    bestSettings(md, ctx, record.sweep.overTest, limit);
    if (!record.targetCells.results.empty()) targetCells(md, ctx, record.targetCells.results);
    paretoSet(md, record.sweep.overTest);
    temporalTable(md, ctx, record.temporal);
    fittingViews(md, ctx, record.sweep.overFit);
    everyMeasurement(md, record.sweep.results);
    fittedValues(md, record.fit.changes);
    std::ofstream out(o.out / "tradeoff.md");
    out << md.str();
    if (!out) throw Error((o.out / "tradeoff.md").string(), "cannot write");
}

} // namespace rtgi::tradeoff
