#include "Integrate.h"

#include <chrono>
#include <cstdint>
#include <string>

#include "Format.h"

namespace rtgi::tradeoff {

IntegratedViews integrateViews(const RunContext& ctx) {
    const Options& o = ctx.options;
    const std::vector<LoadedScene>& scenes = ctx.scenes;
    Bench& bench = *ctx.bench;
    const auto start = std::chrono::steady_clock::now();
    IntegratedViews out;
    for (std::size_t si = 0; si < scenes.size(); ++si)
        for (int vi = 0; vi < int(scenes[si].def.views.size()); ++vi) {
            const bool fit = scenes[si].def.views[std::size_t(vi)].fit;
            if ((o.fitOnly && !fit) || (o.temporalOnly && fit)) continue;
            const bool limits = !o.fitOnly && !o.temporalOnly;
            out.views.push_back(
                integrate(bench, o, scenes[si], si, vi, o.fitOnly ? std::vector<int>{ctx.midRadius} : ctx.radiusIndices, limits));
        }
    if (ctx.targets) {
        bench.resize(std::uint32_t(o.targetWidth), std::uint32_t(o.targetHeight));
        for (std::size_t si = 0; si < scenes.size(); ++si)
            for (int vi = 0; vi < int(scenes[si].def.views.size()); ++vi)
                if (!scenes[si].def.views[std::size_t(vi)].fit)
                    out.targetViews.push_back(integrate(bench, o, scenes[si], si, vi, {ctx.midRadius}, false));
        bench.resize(std::uint32_t(o.width), std::uint32_t(o.height));
    }
    out.seconds = secondsSince(start);
    progress("integrated " + std::to_string(out.views.size() + out.targetViews.size()) + " views in " + fmt(out.seconds, 0) + " s");
    return out;
}

} // namespace rtgi::tradeoff
