#pragma once
// Stage 5 of a run: how each method converges on a still camera. On each test view at the
// middle radius, each method's best setting there (else its fitted one) with temporal
// accumulation on, read after k frames of one sequence that starts from a rebuild, for
// k = 1, 2, 4, ... 32 (--quick: 1, 2, 4). A method without accumulation stays flat.
//
//     const TemporalTable t = measureTemporal(ctx, iv.views, sweep.overTest, fit.fitted);
//     t.db[familyIndex][k];   // mean PSNR sRGB over t.views test views after t.frames[k] frames
#include <vector>

#include "Aggregate.h"
#include "Prepare.h"
#include "ViewData.h"
#include "ao/AOSettings.h"

namespace rtgi::tradeoff {

struct TemporalTable {
    std::vector<int> frames;               // k, the columns
    std::vector<std::vector<double>> db;   // [family][k]: mean capped PSNR sRGB (NaN without test views)
    int views = 0;                         // the test views averaged
};

TemporalTable measureTemporal(const RunContext& ctx, const std::vector<ViewData>& views, const std::vector<Agg>& overTest,
                              const std::vector<ao::AOSettings>& fitted);

} // namespace rtgi::tradeoff
