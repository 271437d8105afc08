#pragma once
// Stage 1b of a run, on the CPU before anything is timed: what a deeper screen would recover
// (issue: a second layer where it pays). On every view at the middle radius, the screen-space
// limit (best thickness) with the G-buffer's one layer, with a second layer (the nearest
// front face at least kMinSeparationRadii behind the first, Mara et al. 2016's deep
// G-buffer), with a guard band of kGuardBand pixels beyond each side, and with both, each
// against the same reference (reference/DeepScreen.h casts the extra layers).
//
//     const LayerStudy study = studyLayers(ctx, integrated.views);
//     writeLayerStudy(ctx, study);   // DIR/layers.md
#include <vector>

#include "Prepare.h"
#include "ViewData.h"

namespace rtgi::tradeoff {

inline constexpr int kGuardBand = 32;                // pixels, at the run's --size (12.5 % of 256)
inline constexpr float kMinSeparationRadii = 0.1f;   // the thinnest thickness: what its slab holds already

enum LayerCase { OneLayer, TwoLayers, OneLayerBand, TwoLayersBand, kLayerCases };

struct LayerRow {
    std::size_t scene = 0;
    int view = 0;
    bool fit = false;
    double db[kLayerCases] = {};          // PSNR sRGB of the limit at its best thickness
    float bestT[kLayerCases] = {};        // that thickness, in radii
    double seconds = 0;                   // casting the layers and marching them
};

struct LayerStudy {
    std::vector<LayerRow> rows;
    double seconds = 0;
};

LayerStudy studyLayers(const RunContext& ctx, const std::vector<ViewData>& views);
void writeLayerStudy(const RunContext& ctx, const LayerStudy& study);

} // namespace rtgi::tradeoff
