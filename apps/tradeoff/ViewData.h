#pragma once
// What rtgi-tradeoff knows of one camera view before anything is timed: the pixels the
// G-buffer covers and, per AO radius, the ray-traced reference and the screen-space limits
// (the same rays marched against the G-buffer's depth as a height field of each thickness in
// kThicknessFactors). integrate makes one; the integrate stage (Integrate.h) makes them all.
//
//     setView(bench, scene, scene.def.views[vi]);   // what every stage does before rendering a view
//     ViewData d = integrate(bench, options, scene, sceneIndex, vi, {1}, true);
//     d.radius.at(1).ref.ao;        // reference occlusion, rows bottom first
//     d.radius.at(1).bestLimit();   // the limit at the thickness that scores best on this view
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <vector>

#include <nlohmann/json.hpp>

#include "Bench.h"
#include "CommandLine.h"
#include "ViewSet.h"
#include "reference/ReferenceAO.h"
#include "reference/ScreenSpaceLimit.h"
#include "scene/CMesh.h"
#include "scene/SceneFraming.h"

namespace rtgi::tradeoff {

// Thicknesses of the screen-space limit's height field, in AO radii (plus infinity).
inline const std::vector<float> kThicknessFactors{0.1f, 0.2f, 0.4f, 0.8f, 1.6f};

// A scene's model on the GPU and its framing; views are set on it (setView).
struct LoadedScene {
    SceneDef def;
    std::shared_ptr<CMesh> mesh;
    SceneFraming framing;
    std::vector<float> radii;   // per radius index, scene units
};

// The reference and the screen-space limits of one view at one radius and size.
struct RadiusData {
    reference::ReferenceResult ref;
    reference::ScreenSpaceLimit limit;
    double limitInfDb = NAN;            // PSNR sRGB of the limit with T = infinity against the reference
    std::vector<double> limitDb;        // ... with each kThicknessFactors (empty: no limit computed)
    std::size_t bestT = 0;              // the thickness with the highest limitDb
    bool hasLimit() const { return !limitDb.empty(); }
    const std::vector<float>& bestLimit() const { return limit.finite[bestT]; }
    double bestDb() const { return hasLimit() ? limitDb[bestT] : NAN; }
};

// The limit's options for a reference made with `ro`: the same rays (its counts, at most
// --limit-rays), radius, offset and seed, every kThicknessFactors, the run's cache.
reference::ScreenSpaceLimitOptions limitOptions(const Options& o, const reference::ReferenceOptions& ro,
                                               const reference::ReferenceResult& ref);

struct ViewData {
    std::size_t scene = 0;   // index into the run's scenes
    int view = 0;            // index into the scene's views
    bool fit = false;        // a fitting view (else a test view)
    int width = 0, height = 0;
    std::vector<std::uint8_t> covered;
    std::map<int, RadiusData> radius;   // by radius index
    nlohmann::json info;                // the view's entry of tradeoff.json's "views"
};

// Shows view `v` of scene `s` on the bench: the model alone at the root, the scene's camera.
void setView(Bench& bench, const LoadedScene& s, const SceneDef::View& v);

// One view at the bench's size: G-buffer, references and (withLimit) the screen-space limits
// for `radii`, each from o.cacheDir when it is there. Writes the reference's (and the
// limit's) image to o.out/heatmaps; prints progress.
ViewData integrate(Bench& bench, const Options& o, const LoadedScene& s, std::size_t sceneIndex, int vi,
                   const std::vector<int>& radii, bool withLimit);

} // namespace rtgi::tradeoff
