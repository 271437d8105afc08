#pragma once
// The first stage of a run, everything the later stages share: the views file read and the
// scenes chosen from it, the baseline read and checked (before any work, so a comparison that
// cannot be made costs nothing), the output folders made, the methods to compare, the bench,
// and each scene's model loaded onto it.
//
//     const RunContext ctx = prepareRun(options);   // throws UsageError, or Error naming a file
//     integrateViews(ctx);                          // ... every later stage reads ctx
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "Baseline.h"
#include "Bench.h"
#include "CommandLine.h"
#include "Families.h"
#include "ViewData.h"
#include "ViewSet.h"

namespace rtgi::tradeoff {

struct RunContext {
    Options options;
    std::chrono::steady_clock::time_point start;   // the run's, for the reports' run time
    std::string loadAtStart;                       // "0.31 0.80 1.02" (MachineLoad.h), in the reports
    ViewSet set;                                   // the views file (radius fractions, the split's reason)
    std::optional<BaselineRun> baseline;           // --baseline's run, its options checked against ours
    std::vector<Family> families;
    std::vector<int> radiusIndices;   // the radii swept (--quick: the middle one)
    int midRadius = 0;                // the radius of the fit, the target cells and the temporal table (r1)
    bool targets = false;             // target cells asked for (a --target-size, not --fit-only)
    std::string renderer;             // "<GL renderer>, OpenGL <version> on EGL"
    // The one thing the stages change: they all render through it. Declared before
    // `scenes`, whose meshes live on its device and so must go first.
    std::unique_ptr<Bench> bench;
    std::vector<LoadedScene> scenes;   // the chosen scenes, views cut to --views; one fitting view at least
};

// Wall-clock seconds from `start` to now (the run's and the integrate stage's times).
double secondsSince(std::chrono::steady_clock::time_point start);

// Prints the scenes' loading; throws UsageError for an unknown scene or a baseline that
// cannot be compared.
RunContext prepareRun(const Options& o);

} // namespace rtgi::tradeoff
