#include "Layers.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>

#include "Format.h"
#include "ViewReference.h"
#include "core/Error.h"
#include "reference/DeepScreen.h"
#include "reference/Metrics.h"

namespace rtgi::tradeoff {
namespace {

// The best thickness's dB of a limit against the reference, and that thickness in radii.
std::pair<double, float> best(const reference::ScreenSpaceLimit& limit, const std::vector<float>& ref,
                              const std::vector<std::uint8_t>& covered, int w, int h) {
    double db = -INFINITY;
    float t = NAN;
    for (std::size_t k = 0; k < limit.finite.size(); ++k) {
        const double d = reference::compareAO(limit.finite[k], ref, covered, w, h).psnrSrgbVisibility;
        if (d > db) db = d, t = kThicknessFactors[k];
    }
    return {db, t};
}

double meanOf(const std::vector<LayerRow>& rows, bool fit, int c) {
    double sum = 0;
    int n = 0;
    for (const LayerRow& r : rows)
        if (r.fit == fit) sum += r.db[c], ++n;
    return n ? sum / n : NAN;
}

} // namespace

LayerStudy studyLayers(const RunContext& ctx, const std::vector<ViewData>& views) {
    const auto start = std::chrono::steady_clock::now();
    Bench& bench = *ctx.bench;
    LayerStudy out;
    for (const ViewData& v : views) {
        const auto at = v.radius.find(ctx.midRadius);
        if (at == v.radius.end() || !at->second.hasLimit()) continue;
        const auto viewStart = std::chrono::steady_clock::now();
        const LoadedScene& s = ctx.scenes[v.scene];
        setView(bench, s, s.def.views[std::size_t(v.view)]);
        bench.run(ao::AOSettings{.method = ao::AOMethod::SSAO}, 0, 1);   // the G-buffer the view was integrated on
        const int w = v.width, h = v.height;
        const EyeGeometry geo = gatherEyeGeometry(bench.scene(), bench.camera().viewDouble());
        const reference::ReferenceScene rs(geo.xyz, geo.indices);
        const GBufferReadback readback = readGBuffer(bench.device(), bench.ao(), bench.camera(), w, h);
        const reference::GBufferSamples samples = gbufferSamples(readback, rs);
        const reference::ScreenProjection projection{.scale = readback.scale, .ortho = readback.ortho};
        const RadiusData& rd = at->second;
        reference::ReferenceOptions ro;
        ro.radius = s.radii[std::size_t(ctx.midRadius)];
        const reference::ScreenSpaceLimitOptions lo = limitOptions(ctx.options, ro, rd.ref);

        LayerRow row{v.scene, v.view, v.fit, {}, {}, 0};
        row.db[OneLayer] = rd.bestDb();
        row.bestT[OneLayer] = kThicknessFactors[rd.bestT];
        for (int c = TwoLayers; c < kLayerCases; ++c) {
            const reference::DeepScreen deep = reference::castDeepScreen(
                rs, samples, projection,
                {.guardBand = c >= OneLayerBand ? kGuardBand : 0, .secondLayer = c == TwoLayers || c == TwoLayersBand,
                 .minSeparation = kMinSeparationRadii * ro.radius});
            const reference::ScreenSpaceLimit limit = reference::computeScreenSpaceLimit(samples, projection, lo, &deep);
            std::tie(row.db[c], row.bestT[c]) = best(limit, rd.ref.ao, v.covered, w, h);
        }
        row.seconds = secondsSince(viewStart);
        progress("[" + s.def.name + " v" + std::to_string(v.view) + "] limit at r" + std::to_string(ctx.midRadius) + ": one layer " +
                 fmt(row.db[OneLayer]) + " dB, two layers " + fmt(row.db[TwoLayers]) + ", one layer + band " +
                 fmt(row.db[OneLayerBand]) + ", both " + fmt(row.db[TwoLayersBand]) + " (" + fmt(row.seconds, 1) + " s)");
        out.rows.push_back(row);
    }
    out.seconds = secondsSince(start);
    return out;
}

void writeLayerStudy(const RunContext& ctx, const LayerStudy& study) {
    const Options& o = ctx.options;
    const std::filesystem::path file = o.out / "layers.md";
    std::ofstream md(file);
    md << "# What a second layer and a guard band would recover\n\n"
       << "Made by `" << o.command << "` (stage 1b, apps/tradeoff/Layers.h) at " << o.width << "x" << o.height << ", radius r"
       << ctx.midRadius << ", in " << fmt(study.seconds, 0) << " s after the views were integrated. "
       << "The screen-space limit (engine/reference/ScreenSpaceLimit.h) at its best thickness per view and case, PSNR sRGB "
          "against the ray-traced reference: with the G-buffer's one layer; with a second layer, per pixel the nearest front face "
       << "at least " << fmt(kMinSeparationRadii, 1)
       << " radii behind the first (a deep G-buffer, Mara et al. 2016); with a guard band of " << kGuardBand
       << " pixels beyond each side of the image; and with both (engine/reference/DeepScreen.h casts them with Embree). "
          "Each layer is a height field of the same thickness.\n\n"
       << "| scene | view | use | one layer | two layers | one layer + band | two layers + band | gain of the second layer |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const LayerRow& r : study.rows) {
        md << "| " << ctx.scenes[r.scene].def.name << " | " << r.view << " | " << (r.fit ? "fit" : "test");
        for (int c = 0; c < kLayerCases; ++c) md << " | " << fmt(r.db[c]) << " (T " << fmt(r.bestT[c], 1) << ")";
        md << " | " << fmt(r.db[TwoLayers] - r.db[OneLayer], 2) << " dB |\n";
    }
    for (bool fit : {false, true}) {
        md << "| mean | | " << (fit ? "fit" : "test");
        for (int c = 0; c < kLayerCases; ++c) md << " | " << fmt(meanOf(study.rows, fit, c));
        md << " | " << fmt(meanOf(study.rows, fit, TwoLayers) - meanOf(study.rows, fit, OneLayer), 2) << " dB |\n";
    }
    md << "\nThe means are of the views' dB.\n";
    if (!md) throw Error(file.string(), "cannot write the layer study");
    progress("wrote " + file.string());
}

} // namespace rtgi::tradeoff
