#pragma once
// The rows of rtgi-tradeoff's tables: each method + setting's mean over the fitting views or
// over the test views, and which rows are on the Pareto front (nothing else both faster and at
// least as accurate). The target cells and the temporal table start from a family's best row.
//
//     const std::vector<Agg> rows = aggregate(results, false);   // over the test views
//     if (const Agg* best = bestOf(rows, familyIndex, 1)) use(best->config.s);   // best at r1
#include <cstddef>
#include <string>
#include <vector>

#include "Measurement.h"

namespace rtgi::tradeoff {

// Mean over results of one method + setting (one row of the report's tables).
struct Agg {
    std::string family, settings;
    std::size_t familyIndex = 0;
    int radiusIndex = 0;
    int n = 0;   // views
    double ms = 0, msMin = 0, msMax = 0, aoMs = 0, psnr = 0, psnrLin = 0, mae = 0, rmse = 0, bias = 0, ssim = 0;
    double limitInf = 0, limitBest = 0, vsLimit = 0;
    bool pareto = false;
    Config config;
};

// The rows of the results on fitting views (fitViews) or on test views, in the order each
// setting was first measured; PSNRs capped before they are averaged.
std::vector<Agg> aggregate(const std::vector<Result>& results, bool fitViews);

// The row of family `fi` with the highest mean PSNR (optionally at one radius).
const Agg* bestOf(const std::vector<Agg>& agg, std::size_t fi, int radiusIndex = -1);

} // namespace rtgi::tradeoff
