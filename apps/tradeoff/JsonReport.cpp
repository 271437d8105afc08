#include "JsonReport.h"

#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "Format.h"
#include "MachineLoad.h"
#include "core/Numbers.h"
#include "core/Error.h"

namespace rtgi::tradeoff {
namespace {

using json = nlohmann::json;

json metricsJson(const reference::AoMetrics& m) {
    return {{"pixels", m.pixels}, {"nanPixels", m.nanPixels}, {"psnrSrgbVisibility", num(m.psnrSrgbVisibility)},
            {"psnrLinear", num(m.psnrLinear)}, {"mae", m.mae}, {"rmse", m.rmse}, {"bias", m.bias},
            {"maxAbsError", m.maxAbsError}, {"ssim", m.ssim}};
}

json resultJson(const Result& r) {
    return json{{"scene", r.scene}, {"view", r.view}, {"use", r.fit ? "fit" : "test"}, {"width", r.width}, {"method", r.family},
                {"settings", r.settings}, {"samples", r.config.s.samples}, {"blur", r.config.s.blur}, {"fp32", r.config.s.fp32},
                {"halfResolution", r.config.s.halfResolution}, {"radiusIndex", r.config.radiusIndex}, {"radius", r.config.s.radius},
                {"strength", r.config.s.strength}, {"parameters", r.config.s.parameters}, {"gpuMs", r.t.ms.toJson()},
                {"aoMs", r.t.aoMs.toJson()}, {"wallMs", r.t.wallMs.toJson()}, {"metrics", metricsJson(r.m)},
                {"psnrSrgbVsLimit", num(r.vsLimitDb)}, {"limitPsnrSrgbInfinite", num(r.limitInfDb)},
                {"limitPsnrSrgbBestT", num(r.limitBestDb)}, {"bvhRayShare", num(r.bvhRayShare)}};
}

json resultsJson(const std::vector<Result>& results) {
    json out = json::array();
    for (const Result& r : results) out.push_back(resultJson(r));
    return out;
}

json aggJson(const std::vector<Agg>& a) {
    json out = json::array();
    for (const Agg& x : a)
        out.push_back({{"method", x.family}, {"settings", x.settings}, {"views", x.n}, {"gpuMs", x.ms}, {"gpuMsMin", x.msMin},
                       {"gpuMsMax", x.msMax}, {"aoMs", x.aoMs}, {"psnrSrgbVisibility", x.psnr}, {"psnrLinear", x.psnrLin},
                       {"mae", x.mae}, {"rmse", x.rmse}, {"bias", x.bias}, {"ssim", x.ssim}, {"limitPsnrSrgbInfinite", x.limitInf},
                       {"limitPsnrSrgbBestT", x.limitBest}, {"psnrSrgbVsLimit", x.vsLimit}, {"pareto", x.pareto}});
    return out;
}

json temporalJson(const std::vector<Family>& fams, const TemporalTable& t) {
    json out = {{"frames", t.frames}, {"views", t.views}, {"methods", json::object()},
                {"pan", {{"seconds", 1.0}, {"frames", kPanFps}, {"walkExtentsPerSecond", kWalkExtentsPerSecond}, {"methods", json::object()}}}};
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        out["methods"][fams[fi].key] = t.db[fi];
        out["pan"]["methods"][fams[fi].key] = num(t.panDb[fi]);
    }
    return out;
}

} // namespace

std::optional<BaselineComparison> writeTradeoffJson(const RunContext& ctx, const RunRecord& record) {
    const Options& o = ctx.options;
    const json jr = resultsJson(record.sweep.results), jt = resultsJson(record.targetCells.results);
    json viewsJson = json::array();
    for (const ViewData& v : record.integrated.views) viewsJson.push_back(v.info);
    for (const ViewData& v : record.integrated.targetViews) viewsJson.push_back(v.info);
    std::optional<BaselineComparison> against;
    if (ctx.baseline) against = compareWithBaseline(*ctx.baseline, measurementsOf({&jr, &jt}));
    json root = {{"tool", "rtgi-tradeoff"}, {"command", o.command},
                 {"machine", {{"cpu", cpuModel()}, {"hardwareThreads", std::thread::hardware_concurrency()}, {"renderer", ctx.renderer},
                              {"loadAverage", {{"start", ctx.loadAtStart}, {"end", cli::loadAverageText()}}}}},
                 {"options", {{"width", o.width}, {"height", o.height}, {"targetWidth", o.targetWidth}, {"targetHeight", o.targetHeight},
                              {"quick", o.quick}, {"minRays", o.minRays}, {"maxRays", o.maxRays}, {"limitRays", o.limitRays}, {"targetStdError", o.targetError},
                              {"warmupFrames", o.warmup}, {"timedFrames", o.frames}, {"radiusFractions", ctx.set.radiusFractions},
                              {"thicknessFactors", kThicknessFactors}}},
                 {"split", ctx.set.splitReason}, {"seconds", record.seconds}, {"integrateSeconds", record.integrated.seconds},
                 {"fit", record.fit.fitJson}, {"fittedDefaults", record.fit.fittedDefaults}, {"views", viewsJson}, {"results", jr},
                 {"targetResults", jt}, {"aggregate", aggJson(record.sweep.overTest)}, {"aggregateFitViews", aggJson(record.sweep.overFit)},
                 {"temporal", temporalJson(ctx.families, record.temporal)}};
    if (against) root["baseline"] = baselineJson(*against);
    std::ofstream out(o.out / "tradeoff.json");
    out << root.dump(1) << "\n";
    if (!out) throw Error((o.out / "tradeoff.json").string(), "cannot write");
    return against;
}

} // namespace rtgi::tradeoff
