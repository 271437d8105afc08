#include "Aggregate.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "Format.h"

namespace rtgi::tradeoff {

std::vector<Agg> aggregate(const std::vector<Result>& results, bool fitViews) {
    std::vector<Agg> agg;
    std::map<std::string, std::size_t> index;
    for (const Result& r : results) {
        if (r.fit != fitViews) continue;
        const std::string key = r.family + " | " + r.settings;
        auto it = index.find(key);
        if (it == index.end()) {
            it = index.emplace(key, agg.size()).first;
            agg.push_back({r.family, r.settings, r.config.family, r.config.radiusIndex});
            agg.back().config = r.config;
        }
        Agg& a = agg[it->second];
        ++a.n;
        a.ms += r.t.ms.median, a.msMin += r.t.ms.min, a.msMax += r.t.ms.max, a.aoMs += r.t.aoMs.median;
        a.psnr += capped(r.m.psnrSrgbVisibility), a.psnrLin += capped(r.m.psnrLinear);
        a.mae += r.m.mae, a.rmse += r.m.rmse, a.bias += r.m.bias, a.ssim += r.m.ssim;
        a.limitInf += capped(r.limitInfDb), a.limitBest += capped(r.limitBestDb), a.vsLimit += capped(r.vsLimitDb);
    }
    for (Agg& a : agg) {
        const double n = a.n;
        for (double* v : {&a.ms, &a.msMin, &a.msMax, &a.aoMs, &a.psnr, &a.psnrLin, &a.mae, &a.rmse, &a.bias, &a.ssim, &a.limitInf,
                          &a.limitBest, &a.vsLimit})
            *v /= n;
    }
    std::vector<std::size_t> order(agg.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return agg[a].ms != agg[b].ms ? agg[a].ms < agg[b].ms : agg[a].psnr > agg[b].psnr;
    });
    double best = -INFINITY;
    for (std::size_t i : order)
        if (agg[i].psnr > best) {
            agg[i].pareto = true;
            best = agg[i].psnr;
        }
    return agg;
}

const Agg* bestOf(const std::vector<Agg>& agg, std::size_t fi, int radiusIndex) {
    const Agg* best = nullptr;
    for (const Agg& a : agg)
        if (a.familyIndex == fi && (radiusIndex < 0 || a.radiusIndex == radiusIndex) && (!best || a.psnr > best->psnr)) best = &a;
    return best;
}

} // namespace rtgi::tradeoff
