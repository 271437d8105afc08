#include "Temporal.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <glm/glm.hpp>

#include "Evaluate.h"
#include "Format.h"
#include "ViewReference.h"
#include "core/Error.h"
#include "reference/Metrics.h"

namespace rtgi::tradeoff {
namespace {

// Frames accumulated in the temporal table.
const std::vector<int> kTemporalFrames{1, 2, 4, 8, 16, 32, 64};

// The temporal table's settings: accumulation on, whatever the method's default.
ao::AOSettings withTemporal(ao::AOSettings s) {
    s.temporal = true;
    return s;
}

// `s` over the pan that ends on the view showView set: kPanFps frames, the camera strafing
// sideways at walking speed, the target with it; the occlusion of the last frame.
std::vector<float> afterPan(const RunContext& ctx, const ViewData& v, const ao::AOSettings& s) {
    Bench& bench = *ctx.bench;
    const SceneDef::View& view = ctx.scenes[v.scene].def.views[std::size_t(v.view)];
    const glm::vec3 forward = glm::normalize(view.target - view.eye);
    glm::vec3 right = glm::cross(forward, glm::vec3(0, 1, 0));
    right = glm::dot(right, right) > 1e-8f ? glm::normalize(right) : glm::vec3(1, 0, 0);
    const float unitsASecond = kWalkExtentsPerSecond * ctx.scenes[v.scene].framing.extent;   // scene units
    bench.ao().setSettings(s);
    bench.ao().resetHistory();
    for (int f = 1; f <= kPanFps; ++f) {
        const glm::vec3 offset = right * (unitsASecond * float(f - kPanFps) / float(kPanFps));   // 0 on the last frame
        bench.camera().lookAt(view.eye + offset, view.target + offset);
        bench.renderFrame(double(f) / kPanFps);
    }
    return readOcclusion(bench.device(), bench.ao(), v.width, v.height);
}

} // namespace

TemporalTable measureTemporal(const RunContext& ctx, const std::vector<ViewData>& views, const std::vector<Agg>& overTest,
                              const std::vector<ao::AOSettings>& fitted) {
    const std::vector<Family>& fams = ctx.families;
    const int mid = ctx.midRadius;
    Bench& bench = *ctx.bench;
    TemporalTable out;
    out.frames = ctx.options.quick ? std::vector<int>{1, 2, 4} : kTemporalFrames;
    out.db.assign(fams.size(), std::vector<double>(out.frames.size(), 0.0));
    out.panDb.assign(fams.size(), 0.0);
    for (const ViewData& v : views) {
        if (v.fit || !v.radius.count(mid)) continue;
        showView(ctx, v);
        ++out.views;
        TemporalTable::PerView& pv = out.perView.emplace_back();
        pv.scene = v.scene, pv.view = v.view;
        pv.at.assign(fams.size(), std::vector<TemporalTable::ViewPoint>(out.frames.size()));
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            const Agg* best = bestOf(overTest, fi, mid);
            ao::AOSettings s = withTemporal(best ? best->config.s : fitted[fi]);
            s.radius = ctx.scenes[v.scene].radii[std::size_t(mid)];
            for (std::size_t k = 0; k < out.frames.size(); ++k) {
                // render() starts the history afresh: this reads exactly k accumulated frames.
                bench.render(s, 0.0, out.frames[k]);
                const std::vector<float> est = readOcclusion(bench.device(), bench.ao(), v.width, v.height);
                const reference::AoMetrics m = reference::compareAO(est, v.radius.at(mid).ref.ao, v.covered, v.width, v.height);
                out.db[fi][k] += capped(m.psnrSrgbVisibility);
                pv.at[fi][k] = {capped(m.psnrSrgbVisibility), capped(m.psnrLinear), m.bias};
            }
            const std::vector<float> panned = afterPan(ctx, v, s);
            out.panDb[fi] += capped(reference::compareAO(panned, v.radius.at(mid).ref.ao, v.covered, v.width, v.height).psnrSrgbVisibility);
            showView(ctx, v);   // the camera back on the view
        }
    }
    for (auto& row : out.db)
        for (double& d : row) d = out.views ? d / out.views : NAN;
    for (double& d : out.panDb) d = out.views ? d / out.views : NAN;
    return out;
}

std::vector<ao::AOSettings> defaultSettings(const RunContext& ctx) {
    std::vector<ao::AOSettings> out;
    for (const Family& f : ctx.families) {
        ao::AOSettings s = f.base;
        s.samples = f.samples[f.samples.size() / 2];
        out.push_back(s);
    }
    return out;
}

void writeTemporalReport(const RunContext& ctx, const TemporalTable& t, double seconds) {
    const Options& o = ctx.options;
    const std::filesystem::path file = o.out / "temporal.md";
    std::ofstream md(file);
    md << "# Convergence on a still camera, and after a pan\n\n"
       << "Made by `" << o.command << "` in " << fmt(seconds / 60.0, 1) << " minutes on " << ctx.renderer << ", " << o.width << "x"
       << o.height << ", radius r" << ctx.midRadius << ", the " << t.views
       << " test views; each method at its defaults (the fitted values in the code) with temporal accumulation on, read after k "
          "frames of one sequence from a fresh history, and after a one-second sideways strafe at the demo's walking speed that "
          "ends on the view (" << kPanFps << " frames). Not timed.\n\n## Mean PSNR sRGB over the test views\n\n| method |";
    for (int k : t.frames) md << " k = " << k << " |";
    md << " after the pan |\n|---|";
    for (std::size_t k = 0; k <= t.frames.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t fi = 0; fi < ctx.families.size(); ++fi) {
        md << "| " << ctx.families[fi].key << " |";
        for (double d : t.db[fi]) md << " " << fmt(d) << " |";
        md << " " << fmt(t.panDb[fi]) << " |\n";
    }
    for (const TemporalTable::PerView& pv : t.perView) {
        md << "\n## " << ctx.scenes[pv.scene].def.name << " view " << pv.view
           << ": PSNR sRGB / PSNR linear / bias after k frames\n\n| method |";
        for (int k : t.frames) md << " k = " << k << " |";
        md << "\n|---|";
        for (std::size_t k = 0; k < t.frames.size(); ++k) md << "---|";
        md << "\n";
        for (std::size_t fi = 0; fi < ctx.families.size(); ++fi) {
            md << "| " << ctx.families[fi].key << " |";
            for (const TemporalTable::ViewPoint& p : pv.at[fi])
                md << " " << fmt(p.srgb) << " / " << fmt(p.linear) << " / " << (p.bias >= 0 ? "+" : "") << fmt(p.bias, 4) << " |";
            md << "\n";
        }
    }
    if (!md) throw Error(file.string(), "cannot write the temporal report");
    progress("wrote " + file.string());
}

} // namespace rtgi::tradeoff
