#include "Fit.h"

#include <cmath>
#include <fstream>

#include "Evaluate.h"
#include "FittedDefaults.h"
#include "Format.h"
#include "core/Error.h"

namespace rtgi::tradeoff {
namespace {

// [family][point][strength]: the sum over fitting views of each view's mean squared error
// of sRGB visibility. The fit maximises the PSNR of their mean, not the mean of their dB:
// a mean of dB is ruled by the views with least occlusion (a view the method cannot miss
// by much scores high whatever it does), and drove methods towards no occlusion at all.
using FitScores = std::vector<std::vector<std::vector<double>>>;

// Renders every grid point and strength of every family on each fitting view; returns the
// scores and fills `viewList` (tradeoff.json's fit "views").
FitScores scoreGrid(const RunContext& ctx, const std::vector<const ViewData*>& fitViews, nlohmann::json& viewList) {
    const std::vector<Family>& fams = ctx.families;
    FitScores fitScores(fams.size());
    for (std::size_t fi = 0; fi < fams.size(); ++fi)
        fitScores[fi].assign(gridPoints(fams[fi]).size(), std::vector<double>(fams[fi].strengthGrid.size(), 0.0));
    for (const ViewData* v : fitViews) {
        showView(ctx, *v);
        const LoadedScene& scene = ctx.scenes[v->scene];
        const std::string tag = scene.def.name + " v" + std::to_string(v->view);
        viewList.push_back({{"scene", scene.def.name}, {"view", v->view}});
        progress("[" + tag + "] fitting (fitting view)");
        const float radius = scene.radii[std::size_t(ctx.midRadius)];
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            const Family& f = fams[fi];
            const auto points = gridPoints(f);
            for (std::size_t pi = 0; pi < points.size(); ++pi)
                for (std::size_t si = 0; si < f.strengthGrid.size(); ++si) {
                    ao::AOSettings s = f.base;
                    s.samples = f.samples[f.samples.size() / 2];
                    s.radius = radius;
                    s.strength = f.strengthGrid[si];
                    for (std::size_t p = 0; p < f.fitted.size(); ++p) s.set(f.fitted[p]->key, points[pi][p]);
                    fitScores[fi][pi][si] +=
                        std::pow(10.0, -capped(evaluate(ctx, *v, s, ctx.midRadius, 1, 1, nullptr).m.psnrSrgbVisibility) / 10.0);
                }
        }
    }
    return fitScores;
}

} // namespace

FitResult fitMethods(const RunContext& ctx, const std::vector<ViewData>& views) {
    const Options& o = ctx.options;
    const std::vector<Family>& fams = ctx.families;
    FitResult out;
    for (const ViewData& v : views)
        if (v.fit) out.fitViews.push_back(&v);
    const std::vector<const ViewData*>& fitViews = out.fitViews;
    nlohmann::json fitViewList = nlohmann::json::array();
    const FitScores fitScores = scoreGrid(ctx, fitViews, fitViewList);

    std::vector<CaseFit> caseFits;
    out.fitJson = {{"views", fitViewList},
                   {"radiusIndex", ctx.midRadius},
                   {"criterion", "max PSNR of sRGB visibility of the fitting views' mean squared error"},
                   {"methods", nlohmann::json::object()}};
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Family& f = fams[fi];
        const auto points = gridPoints(f);
        std::size_t bp = 0, bs = 0;
        for (std::size_t pi = 0; pi < points.size(); ++pi)
            for (std::size_t si = 0; si < f.strengthGrid.size(); ++si)
                if (fitScores[fi][pi][si] < fitScores[fi][bp][bs]) bp = pi, bs = si;
        ao::AOSettings s = f.base;
        s.strength = f.strengthGrid[bs];
        CaseFit cf{f.key, s.strength, {}};
        nlohmann::json mj = {{"samples", f.samples[f.samples.size() / 2]}, {"blur", false}, {"strengthGrid", f.strengthGrid},
                             {"strength", s.strength}, {"evaluations", points.size() * f.strengthGrid.size() * fitViews.size()}};
        std::string found;
        for (std::size_t p = 0; p < f.fitted.size(); ++p) {
            const std::string key(f.fitted[p]->key);
            s.set(key, points[bp][p]);
            cf.parameters[key] = points[bp][p];
            mj[key + "Grid"] = f.grids[p];
            mj[key] = points[bp][p];
            found += ", " + key + " " + fmt(points[bp][p], 4);
        }
        const double db = fitViews.empty() ? NAN : 10.0 * std::log10(double(fitViews.size()) / fitScores[fi][bp][bs]);
        mj["psnrSrgbVisibility"] = num(db);
        out.fitJson["methods"][f.key] = mj;
        out.fitted.push_back(s);
        out.fitDb.push_back(db);
        caseFits.push_back(cf);
        progress("fit " + f.key + ": strength " + fmt(s.strength, 4) + found + " -> mean " + fmt(db) + " dB (PSNR of the mean MSE) over " +
                 std::to_string(fitViews.size()) + " fitting views");
    }
    out.fittedDefaults = fittedDefaultsJson(caseFits, o.command);
    {
        std::ofstream file(o.out / "fitted-defaults.json");
        file << out.fittedDefaults.dump(1) << "\n";
        if (!file) throw Error((o.out / "fitted-defaults.json").string(), "cannot write");
    }
    out.changes = codeChangesFor(out.fittedDefaults);
    progress(out.changes.empty() ? "the code's defaults are the fitted values" : "to make the fitted values the code's defaults:");
    for (const std::string& c : out.changes) progress("  " + c);
    return out;
}

} // namespace rtgi::tradeoff
