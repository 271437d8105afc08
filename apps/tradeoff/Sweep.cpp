#include "Sweep.h"

#include <cmath>
#include <iostream>
#include <string>
#include <utility>

#include "Evaluate.h"
#include "Format.h"
#include "ViewReference.h"
#include "reference/HeatMap.h"

namespace rtgi::tradeoff {
namespace {

// The settings swept on a view of a scene with these radii, each family from its fitted values.
std::vector<Config> sweptConfigs(const RunContext& ctx, const std::vector<float>& radii, const std::vector<ao::AOSettings>& fitted) {
    std::vector<Config> configs;
    for (std::size_t fi = 0; fi < ctx.families.size(); ++fi)
        for (int spl : ctx.families[fi].samples)
            for (int ri : ctx.radiusIndices)
                for (bool blur : {false, true})
                    for (int variant = 0; variant < 4; ++variant) {
                        const bool fp32 = variant & 1, half = variant & 2;
                        if (variant != 0 && ri != ctx.midRadius) continue;   // precision/resolution at the middle radius
                        Config c{fi, fitted[fi], ri};
                        c.s.samples = spl;
                        c.s.radius = radii[std::size_t(ri)];
                        c.s.blur = blur;
                        c.s.fp32 = fp32;
                        c.s.halfResolution = half;
                        configs.push_back(c);
                    }
    return configs;
}

} // namespace

SweepResult sweepSettings(const RunContext& ctx, const std::vector<ViewData>& views, const FitResult& fit) {
    const Options& o = ctx.options;
    const std::vector<Family>& fams = ctx.families;
    SweepResult out;
    for (const ViewData& v : views) {
        showView(ctx, v);
        const std::string& name = ctx.scenes[v.scene].def.name;
        const std::string tag = name + " v" + std::to_string(v.view);
        const std::vector<Config> configs = sweptConfigs(ctx, ctx.scenes[v.scene].radii, fit.fitted);
        std::vector<double> bestPsnr(fams.size(), -INFINITY);
        std::vector<std::vector<float>> bestImage(fams.size());
        std::vector<int> bestRadius(fams.size(), ctx.midRadius);
        for (std::size_t ci = 0; ci < configs.size(); ++ci) {
            const Config& c = configs[ci];
            std::vector<float> img;
            Result r = evaluate(ctx, v, c.s, c.radiusIndex, o.warmup, o.frames, &img);
            r.family = fams[c.family].key;
            r.settings = c.label();
            r.config = c;
            if (r.m.psnrSrgbVisibility > bestPsnr[c.family]) {
                bestPsnr[c.family] = r.m.psnrSrgbVisibility;
                bestImage[c.family] = std::move(img);
                bestRadius[c.family] = c.radiusIndex;
            }
            out.results.push_back(std::move(r));
            std::cerr << "\r[" << tag << "] sweep " << (ci + 1) << "/" << configs.size() << "   " << std::flush;
        }
        std::cerr << "\r";
        progress("[" + tag + "] swept " + std::to_string(configs.size()) + " settings");
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            if (bestImage[fi].empty()) continue;
            const auto& ref = v.radius.at(bestRadius[fi]).ref;
            reference::writeErrorHeatMap(o.out / "heatmaps" / (name + "-v" + std::to_string(v.view) + "-" + fams[fi].key + ".png"),
                                         flipRows(bestImage[fi], v.width, v.height), flipRows(ref.ao, v.width, v.height),
                                         flipRows(v.covered, v.width, v.height), v.width, v.height, 0.25f);
        }
    }
    out.overTest = aggregate(out.results, false);
    out.overFit = aggregate(out.results, true);
    return out;
}

} // namespace rtgi::tradeoff
