#include "TargetCells.h"

#include <cstdint>
#include <string>
#include <utility>

#include "Evaluate.h"
#include "Format.h"

namespace rtgi::tradeoff {

TargetCells measureTargetCells(const RunContext& ctx, const std::vector<ViewData>& targetViews, const std::vector<Agg>& overTest) {
    const Options& o = ctx.options;
    TargetCells out;
    if (!ctx.targets || targetViews.empty()) return out;
    Bench& bench = *ctx.bench;
    bench.resize(std::uint32_t(o.targetWidth), std::uint32_t(o.targetHeight));
    for (const ViewData& v : targetViews) {
        showView(ctx, v);
        for (std::size_t fi = 0; fi < ctx.families.size(); ++fi) {
            const Agg* best = bestOf(overTest, fi, ctx.midRadius);
            if (!best) continue;
            ao::AOSettings s = best->config.s;
            s.radius = ctx.scenes[v.scene].radii[std::size_t(ctx.midRadius)];
            Result r = evaluate(ctx, v, s, ctx.midRadius, o.warmup, o.frames, nullptr);
            r.family = ctx.families[fi].key;
            r.settings = best->settings;
            r.config = best->config;
            out.results.push_back(std::move(r));
        }
        progress("[" + ctx.scenes[v.scene].def.name + " v" + std::to_string(v.view) + "] target cells at " + std::to_string(v.width) + "x" +
                 std::to_string(v.height));
    }
    bench.resize(std::uint32_t(o.width), std::uint32_t(o.height));
    return out;
}

} // namespace rtgi::tradeoff
