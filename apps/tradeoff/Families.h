#pragma once
// What rtgi-tradeoff compares: one Family a technique case of the registry
// (ao/techniques/TechniqueRegistry.h), with the sample counts it is swept at and the grids
// its free parameters (strength, and each technique parameter with a fit grid) are fitted
// over. A new method reaches every stage by becoming a registry case:
//
//     for (const Family& f : families(quick))
//         for (const std::vector<float>& point : gridPoints(f))   // one value per f.fitted
//             for (float strength : f.strengthGrid) tryOnFittingViews(f, point, strength);
#include <string>
#include <vector>

#include "ao/AOSettings.h"
#include "ao/techniques/TechniqueRegistry.h"

namespace rtgi::tradeoff {

struct Family {
    std::string key;           // ssao, haao-near-square, ...
    ao::AOSettings base;       // the method, the parameter the case fixes, its default strength
    std::vector<int> samples;  // swept; the fit uses the middle one
    std::vector<float> strengthGrid;
    std::vector<const ao::ParameterSpec*> fitted;   // technique parameters searched ...
    std::vector<std::vector<float>> grids;          // ... over these grids
};

// Every registry case, in registry order; `quick`: the coarse grids.
std::vector<Family> families(bool quick);

// Every combination of the family's parameter grids (the first parameter outermost).
std::vector<std::vector<float>> gridPoints(const Family& f);

} // namespace rtgi::tradeoff
