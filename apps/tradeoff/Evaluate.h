#pragma once
// One AO setting on one view, rendered on the bench, timed and compared with the view's
// reference and best-T screen-space limit: what the fit, the sweep and the target cells each
// do many times over.
//
//     showView(ctx, v);   // once a view: the camera and model
//     Result r = evaluate(ctx, v, settings, radiusIndex, warmup, frames, &image);
//     // r.m: metrics against the reference; r.family, r.settings, r.config: the caller's to fill
#include <vector>

#include "Measurement.h"
#include "Prepare.h"
#include "ViewData.h"
#include "ao/AOSettings.h"

namespace rtgi::tradeoff {

// Sets the bench on view `v`'s scene and camera.
void showView(const RunContext& ctx, const ViewData& v);

// Renders `s` on the view showView set (warmup, then `frames` timed frames) and compares the
// last frame's occlusion at radius `radiusIndex`; `keep`, when given, receives that occlusion
// (rows bottom first).
Result evaluate(const RunContext& ctx, const ViewData& v, const ao::AOSettings& s, int radiusIndex, int warmup, int frames,
                std::vector<float>* keep);

} // namespace rtgi::tradeoff
