#include "Evaluate.h"

#include <cmath>
#include <utility>

#include "ViewReference.h"
#include "reference/Metrics.h"

namespace rtgi::tradeoff {

void showView(const RunContext& ctx, const ViewData& v) {
    const LoadedScene& s = ctx.scenes[v.scene];
    setView(*ctx.bench, s, s.def.views[std::size_t(v.view)]);
}

Result evaluate(const RunContext& ctx, const ViewData& v, const ao::AOSettings& s, int radiusIndex, int warmup, int frames,
                std::vector<float>* keep) {
    Bench& bench = *ctx.bench;
    const Timing t = bench.run(s, warmup, frames);
    std::vector<float> est = readOcclusion(bench.device(), bench.ao(), v.width, v.height);
    const auto counts = bench.ao().rayCounts();
    const RadiusData& rd = v.radius.at(radiusIndex);
    Result r;
    r.scene = ctx.scenes[v.scene].def.name;
    r.view = v.view;
    r.fit = v.fit;
    r.width = v.width;
    r.t = t;
    r.m = reference::compareAO(est, rd.ref.ao, v.covered, v.width, v.height);
    r.vsLimitDb = rd.hasLimit() ? reference::compareAO(est, rd.bestLimit(), v.covered, v.width, v.height).psnrSrgbVisibility : NAN;
    r.limitInfDb = rd.limitInfDb;
    r.limitBestDb = rd.bestDb();
    if (counts && counts->cast > 0) r.bvhRayShare = double(counts->traced) / double(counts->cast);
    if (keep) *keep = std::move(est);
    return r;
}

} // namespace rtgi::tradeoff
