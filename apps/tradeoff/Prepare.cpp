#include "Prepare.h"

#include <algorithm>
#include <filesystem>

#include "BuiltinBackends.h"
#include "Format.h"
#include "MachineLoad.h"
#include "core/Error.h"
#include "model/ModelFactory.h"

namespace fs = std::filesystem;

namespace rtgi::tradeoff {
namespace {

// The scenes of --scenes with their views cut to --views. Without a fitting view among those
// chosen, the first view is the fit's, and says so.
std::vector<SceneDef> chooseScenes(const Options& o, const ViewSet& set) {
    std::vector<SceneDef> chosen;
    for (const auto& name : o.scenes) {
        auto it = std::find_if(set.scenes.begin(), set.scenes.end(), [&](const SceneDef& d) { return d.name == name; });
        if (it == set.scenes.end()) throw UsageError("unknown scene '" + name + "' (not in " + o.viewsFile.string() + ")");
        SceneDef d = *it;
        if (o.views > 0 && int(d.views.size()) > o.views) d.views.resize(std::size_t(o.views));
        if (d.views.empty()) throw Error(d.name, "no views in " + o.viewsFile.string());
        chosen.push_back(d);
    }
    bool anyFit = false;
    for (const SceneDef& d : chosen)
        for (const auto& v : d.views) anyFit |= v.fit;
    if (!anyFit) {
        chosen.front().views.front().fit = true;
        progress("no fitting view among those chosen: fitting on " + chosen.front().name + " view 0");
    }
    return chosen;
}

std::vector<int> chosenRadii(const Options& o, std::size_t count) {
    if (o.quick || o.layersOnly) return {int(count / 2)};
    std::vector<int> r;
    for (int i = 0; i < int(count); ++i) r.push_back(i);
    return r;
}

std::vector<LoadedScene> loadScenes(const Options& o, const std::vector<SceneDef>& chosen, const std::vector<float>& fractions,
                                    Bench& bench) {
    std::vector<LoadedScene> scenes;
    for (const SceneDef& def : chosen) {
        const fs::path file = o.scenesDir / def.file;
        progress("[" + def.name + "] loading " + file.string());
        const C3DModel model = loadModel(file);
        LoadedScene s{def, CMesh::create(bench.device(), model, def.name), frameScene(model.bounds()), {}};
        for (float f : fractions) s.radii.push_back(f * s.framing.diagonal);
        progress("[" + def.name + "] " + std::to_string(s.mesh->triangleCount()) + " triangles, diagonal " + fmt(s.framing.diagonal));
        scenes.push_back(std::move(s));
    }
    return scenes;
}

} // namespace

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

RunContext prepareRun(const Options& o) {
    RunContext ctx;
    ctx.options = o;
    ctx.start = std::chrono::steady_clock::now();
    ctx.loadAtStart = cli::loadAverageText();
    ctx.set = loadViewSet(o.viewsFile);
    const std::vector<float>& fractions = ctx.set.radiusFractions;
    if (!o.baseline.empty()) {
        ctx.baseline = loadBaseline(o.baseline);
        const std::vector<double> radii(fractions.begin(), fractions.end());
        if (auto why = baselineMismatch(*ctx.baseline, {o.warmup, o.frames, radii})) throw UsageError("--baseline: " + *why);
    }
    const std::vector<SceneDef> chosen = chooseScenes(o, ctx.set);
    ctx.radiusIndices = chosenRadii(o, fractions.size());
    ctx.midRadius = int(fractions.size() / 2);
    ctx.targets = o.targetWidth > 0 && !o.fitOnly && !o.layersOnly;

    fs::create_directories(o.cacheDir);
    fs::create_directories(o.out / "heatmaps");
    ctx.families = families(o.quick);

    registerBuiltinBackends();
    ctx.bench = std::make_unique<Bench>(o.width, o.height, o.backend);
    const render::DeviceInfo gl = ctx.bench->device().info();
    ctx.renderer = o.backend == "gl" ? gl.renderer + ", OpenGL " + gl.version + " on EGL" : gl.renderer + ", " + gl.version + " (" + o.backend + ")";
    ctx.scenes = loadScenes(o, chosen, fractions, *ctx.bench);
    return ctx;
}

} // namespace rtgi::tradeoff
