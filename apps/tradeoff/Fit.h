#pragma once
// Stage 2 of a run: each method's strength and fit-grid parameters, by exhaustive grid search
// on the fitting views only (views.json "use": "fit") at the middle radius, without blur, fp16,
// full resolution, maximising the PSNR sRGB of the fitting views' mean squared error. The
// fitted values are each method's settings in every later stage, and its defaults in the code
// (FittedDefaults.h).
//
//     const FitResult fit = fitMethods(ctx, iv.views);   // writes DIR/fitted-defaults.json
//     fit.fitted[familyIndex];                            // the settings the sweep starts from
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Prepare.h"
#include "ViewData.h"
#include "ao/AOSettings.h"

namespace rtgi::tradeoff {

struct FitResult {
    std::vector<const ViewData*> fitViews;   // the views fitted on (into the stage's `views`)
    std::vector<ao::AOSettings> fitted;      // per family: its base settings with the fitted values
    std::vector<double> fitDb;               // per family: PSNR sRGB of the fitting views' mean MSE at the fit
    nlohmann::json fitJson;                  // tradeoff.json's "fit"
    nlohmann::json fittedDefaults;           // fitted-defaults.json (FittedDefaults.h)
    std::vector<std::string> changes;        // the code edits that make the fit the defaults (empty: none)
};

// Prints each method's fit and the code changes it asks for; writes o.out/fitted-defaults.json.
FitResult fitMethods(const RunContext& ctx, const std::vector<ViewData>& views);

} // namespace rtgi::tradeoff
