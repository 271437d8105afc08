#include "Temporal.h"

#include <cmath>

#include <glm/glm.hpp>

#include "Evaluate.h"
#include "Format.h"
#include "ViewReference.h"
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
    const float metresASecond = kWalkExtentsPerSecond * ctx.scenes[v.scene].framing.extent;
    bench.ao().setSettings(s);
    bench.ao().resetHistory();
    for (int f = 1; f <= kPanFps; ++f) {
        const glm::vec3 offset = right * (metresASecond * float(f - kPanFps) / float(kPanFps));   // 0 on the last frame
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
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            const Agg* best = bestOf(overTest, fi, mid);
            ao::AOSettings s = withTemporal(best ? best->config.s : fitted[fi]);
            s.radius = ctx.scenes[v.scene].radii[std::size_t(mid)];
            for (std::size_t k = 0; k < out.frames.size(); ++k) {
                // render() starts the history afresh: this reads exactly k accumulated frames.
                bench.render(s, 0.0, out.frames[k]);
                const std::vector<float> est = readOcclusion(bench.device(), bench.ao(), v.width, v.height);
                out.db[fi][k] += capped(reference::compareAO(est, v.radius.at(mid).ref.ao, v.covered, v.width, v.height).psnrSrgbVisibility);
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

} // namespace rtgi::tradeoff
