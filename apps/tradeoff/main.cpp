// rtgi-tradeoff: measured error versus GPU time of every AO method and setting, against
// the ray-traced reference of exactly what the GPU rendered (ViewReference.h), and against
// the screen-space limit of the same G-buffer (reference/ScreenSpaceLimit.h).
//
//     rtgi-tradeoff --out DIR [--size WxH] [--target-size WxH] [--scenes sponza,sibenik,cornell]
//                   [--views N] [--quick] [--fit-only | --integrate-only] [--cache DIR] [--threads N] ...
//
// The run, in phases, so nothing CPU-heavy runs while the GPU is timed:
//  1. integrate: per view and radius, the G-buffer, the reference and the screen-space
//     limits (cached in --cache, default DIR/cache);
//  2. fit: each method's strength and fit-grid parameters, on the fitting views only
//     (views.json "use": "fit"), maximising the PSNR sRGB of their mean squared error;
//  3. sweep: every setting on every view, timed (min/median/max over --frames);
//  4. target cells: each method's best setting at --target-size on the test views, r1;
//  5. temporal: dB after 1, 2, 4, ... 32 still frames, test views, r1.
// Writes DIR/tradeoff.md, tradeoff.json, tradeoff.png, fitted-defaults.json, heatmaps/*.png.
// Exit codes: 0 done, 1 failure, 2 bad command line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "Baseline.h"
#include "BuiltinBackends.h"
#include "FittedDefaults.h"
#include "Plot.h"
#include "ProgramOptions.h"
#include "ViewReference.h"
#include "ViewSet.h"
#include "ao/CAORenderer.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "app/COffscreenRenderer.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "core/Numbers.h"
#include "model/ModelFactory.h"
#include "reference/HeatMap.h"
#include "reference/Metrics.h"
#include "reference/ScreenSpaceLimit.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/SceneFraming.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace rtgi;
using namespace rtgi::tradeoff;
using rtgi::ao::AOMethod;
using rtgi::ao::AOSettings;

namespace {

// Thicknesses of the screen-space limit's height field, in AO radii (plus infinity).
const std::vector<float> kThicknessFactors{0.1f, 0.2f, 0.4f, 0.8f, 1.6f};
// Frames accumulated in the temporal table.
const std::vector<int> kTemporalFrames{1, 2, 4, 8, 16, 32};

struct Options {
    fs::path out;
    int width = 256, height = 256;
    int targetWidth = 512, targetHeight = 512;   // 0: no target cells
    std::vector<std::string> scenes{"sponza", "sibenik", "cornell"};
    int views = -1;   // -1: all in the file
    bool quick = false, fitOnly = false, integrateOnly = false;
    int threads = 0;
    int minRays = 256, maxRays = 1024;
    int limitRays = 256;   // the screen-space limit marches the first this many of each pixel's reference rays
    float targetError = 0.01f;
    int warmup = 3, frames = 7;
    fs::path viewsFile = RTGI_TRADEOFF_VIEWS;
    fs::path scenesDir, cacheDir;
    fs::path baseline;   // an earlier run's tradeoff.json to compare with (empty: none)
    fs::path compare;    // a finished run's tradeoff.json to compare with the baseline instead of running
    std::string command;
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// A path as a report prints it: inside the working folder, relative to it, so a committed
// report does not carry the machine's folders.
std::string shownPath(const std::string& arg) {
    if (const fs::path p(arg); p.is_absolute())
        if (const fs::path r = p.lexically_relative(fs::current_path()); !r.empty() && *r.begin() != "..") return r.string();
    return arg;
}

// Fills `o` from the command line; std::nullopt when there is work to do, else the exit
// code (0 after --help, 2 after a bad command line, its message printed).
std::optional<int> parse(int argc, char** argv, Options& o) {
    for (int i = 0; i < argc; ++i) o.command += (i ? " " : "") + shownPath(argv[i]);
    CLI::App app{"Sweeps every AO method and setting over fixed views of Sponza, Sibenik and a Cornell\n"
                 "box, timing each on the GPU and comparing it with a ray-traced reference and with the\n"
                 "screen-space limit (what the G-buffer alone can give).",
                 "rtgi-tradeoff"};
    cli::setUp(app);
    app.footer("exit codes: 0 done, 1 failure, 2 bad command line");
    CLI::Option* out = app.add_option("--out", o.out, "output folder (tradeoff.md/.json/.png, fitted-defaults.json, heatmaps/); required unless --compare")
                           ->type_name("DIR");
    app.add_option_function<std::string>(
           "--size",
           [&](const std::string& s) {
               const auto size = cli::toSize(s);
               o.width = int(size.width), o.height = int(size.height);
           },
           "render size (default 256x256; the reference costs per pixel)")
        ->check(cli::sizeWxH(8, 4096))
        ->type_name("WxH");
    app.add_option_function<std::string>(
           "--target-size",
           [&](const std::string& s) {
               const auto size = cli::toSize(s);
               o.targetWidth = int(size.width), o.targetHeight = int(size.height);
           },
           "size of the target cells: each method's best setting on the test views at r1 (default 512x512)")
        ->check(cli::sizeWxH(8, 4096))
        ->type_name("WxH");
    app.add_option_function<std::string>(
           "--scenes",
           [&](const std::string& list) {
               o.scenes.clear();
               std::stringstream ss(list);
               for (std::string s; std::getline(ss, s, ',');)
                   if (!s.empty()) o.scenes.push_back(s);
           },
           "comma-separated: sponza,sibenik,cornell (default all)")
        ->check(CLI::Validator(
            [](std::string& list) { return list.find_first_not_of(',') == std::string::npos ? "is empty" : ""; }, "",
            "scene list"))
        ->type_name("LIST");
    app.add_option("--views", o.views, "first N views of each scene (default all in the views file)")
        ->check(cli::atLeast(1))
        ->type_name("N");
    app.add_flag("--quick", o.quick, "middle radius only, a coarse parameter fit, fewer frames, no target cells, short temporal table");
    CLI::Option* fitOnly = app.add_flag("--fit-only", o.fitOnly, "integrate and fit only: write fitted-defaults.json and stop");
    CLI::Option* integrateOnly =
        app.add_flag("--integrate-only", o.integrateOnly, "fill the cache (references and limits of every view and target cell) and stop")
            ->excludes(fitOnly);
    app.add_option("--cache", o.cacheDir, "reference and screen-space limit cache (default DIR/cache)")->type_name("DIR");
    CLI::Option* baseline =
        app.add_option("--baseline", o.baseline,
                       "an earlier run's tradeoff.json: report how every PSNR moved against it (refused if its --frames, --warmup or radii differ)")
            ->excludes(fitOnly)
            ->excludes(integrateOnly)
            ->type_name("FILE");
    app.add_option("--compare", o.compare,
                   "a finished run's tradeoff.json: compare it with --baseline, print the comparison and stop (renders nothing)")
        ->needs(baseline)
        ->excludes(out)
        ->type_name("FILE");
    app.add_option("--threads", o.threads, "reference threads (default 0 = all)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--min-rays", o.minRays, "reference rays per batch (default 256)")->type_name("N");
    app.add_option("--max-rays", o.maxRays, "reference rays at most per pixel (default 1024)")->type_name("N");
    app.add_option("--limit-rays", o.limitRays, "screen-space limit: the first N of each pixel's reference rays (default 256; 0 = all)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--target-error", o.targetError, "reference per-pixel standard error goal (default 0.01)")
        ->check(cli::positive())
        ->type_name("E");
    app.add_option("--warmup", o.warmup, "frames before timing (default 3)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--frames", o.frames, "timed frames, min/median/max reported (default 7)")
        ->check(cli::atLeast(1))
        ->type_name("N");
    app.add_option("--views-file", o.viewsFile, "camera views and their fit/test split (default apps/tradeoff/views.json)")
        ->type_name("FILE");
    app.add_option("--scenes-dir", o.scenesDir, "scene folder (default $RTGI_SCENES or ../shared/scenes)")
        ->type_name("DIR");
    auto check = [&] {
        if (o.out.empty() && o.compare.empty()) cli::usageError("--out is required (or --compare with --baseline)");
        if (o.minRays < 1 || o.maxRays < o.minRays || o.maxRays > 65535)
            cli::usageError("need 1 <= --min-rays <= --max-rays <= 65535");
    };
    if (auto exit = cli::parse(app, argc, argv, check)) return exit;
    if (o.quick) {
        o.warmup = std::min(o.warmup, 2);
        o.frames = std::min(o.frames, 3);
        o.targetWidth = o.targetHeight = 0;
    }
    if (o.scenesDir.empty()) {
        const char* env = std::getenv("RTGI_SCENES");
        o.scenesDir = env && *env ? fs::path(env) : fs::path(RTGI_DEFAULT_SCENES);
    }
    if (o.cacheDir.empty()) o.cacheDir = o.out / "cache";
    // Reports name the runs they compare as the command line does.
    for (fs::path* p : {&o.baseline, &o.compare})
        if (!p->empty()) *p = shownPath(p->string());
    return std::nullopt;
}

void progress(const std::string& s) { std::cerr << s << std::endl; }
std::string fmt(double v, int decimals = 2) { return fixed(v, decimals); }
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
// PSNR is +infinity for identical images; tables and means cap it.
double capped(double db) { return std::min(db, 99.0); }

// ---- what is swept ------------------------------------------------------------------

// A method as compared (the registry's cases, ao/techniques/TechniqueRegistry.h): its own
// free parameters, strength and each technique parameter with a fit grid, are fitted on
// the fitting views.
struct Family {
    std::string key;           // ssao, haao-near-square, ...
    AOSettings base;           // the method, the parameter the case fixes, its default strength
    std::vector<int> samples;
    std::vector<float> strengthGrid;
    std::vector<const ao::ParameterSpec*> fitted;   // technique parameters searched ...
    std::vector<std::vector<float>> grids;          // ... over these grids
};

std::vector<Family> families(bool quick) {
    const std::vector<float> strength = quick ? std::vector<float>{0.5f, 1.0f, 2.0f}
                                              : std::vector<float>{0.0625f, 0.09f, 0.125f, 0.18f, 0.25f, 0.35f, 0.5f, 0.7f,
                                                                   1.0f, 1.4f, 2.0f, 2.8f, 4.0f, 5.6f, 8.0f};
    std::vector<Family> out;
    for (const ao::TechniqueCase& c : ao::techniqueCases()) {
        Family f{c.key, c.settings, c.tradeoffSamples, strength, c.fitted, {}};
        for (const ao::ParameterSpec* p : c.fitted) {
            const auto g = quick ? p->quickFitGrid : p->fitGrid;
            f.grids.emplace_back(g.begin(), g.end());
        }
        out.push_back(std::move(f));
    }
    return out;
}

// Every combination of the family's parameter grids (the first parameter outermost).
std::vector<std::vector<float>> gridPoints(const Family& f) {
    std::vector<std::vector<float>> points{{}};
    for (const auto& grid : f.grids) {
        std::vector<std::vector<float>> next;
        for (const auto& p : points)
            for (float v : grid) {
                next.push_back(p);
                next.back().push_back(v);
            }
        points = std::move(next);
    }
    return points;
}

struct Config {
    std::size_t family = 0;
    AOSettings s;
    int radiusIndex = 0;
    std::string label() const {
        return std::to_string(s.samples) + " spl, " + (s.blur ? "blur" : "no blur") + ", r" + std::to_string(radiusIndex) + ", " +
               (s.fp32 ? "fp32" : "fp16") + ", " + (s.halfResolution ? "half" : "full");
    }
};

// min / median / max of timed frames.
struct Spread {
    double min = NAN, median = NAN, max = NAN;
    static Spread of(const std::vector<double>& v) {
        if (v.empty()) return {};
        return {*std::min_element(v.begin(), v.end()), rtgi::median(v), *std::max_element(v.begin(), v.end())};
    }
    std::string text() const { return fmt(median) + " (" + fmt(min) + "–" + fmt(max) + ")"; }
    json toJson() const { return {{"min", num(min)}, {"median", num(median)}, {"max", num(max)}}; }
};

struct Timing {
    Spread ms, aoMs, wallMs;
};

// Which timed passes are the AO's cost: everything but the G-buffer and the composite, so
// a technique's passes, the blur and any denoise or temporal pass a technique or the
// renderer adds all count without naming them here.
bool isAoPass(const std::string& pass) { return pass != "gbuffer" && pass != "composite"; }

// The tool's renderer, plus the timing of a setting on the current view.
// GL on EGL without debug checks: the timings are the tool's product.
struct Bench : COffscreenRenderer {
    Bench(int width, int height)
        : COffscreenRenderer({.width = std::uint32_t(width), .height = std::uint32_t(height), .debug = false,
                              .label = "tradeoff.frame"}) {}

    // Renders warm-up then timed frames; GPU times are sums of passTimesMs. Every AO step
    // runs as a timed pass of its own (the renderer unfused): fused, the composite would do
    // the blur's vertical taps and the half-resolution upsample, and their cost would not
    // count as the AO's. The AO buffers are the same either way (tests/ao/fused_passes_test.cpp).
    Timing run(const AOSettings& s, int warmup, int frames) {
        ao().setFusedPasses(false);
        ao().setSettings(s);
        // A setting that needs no rebuild (strength, a parameter) keeps the temporal history:
        // each measurement starts its own, so no frame of the last setting is blended in.
        ao().resetHistory();
        // passTimesMs() reports the frame two before: two more frames before timing, so
        // no timed value comes from a warm-up frame (the first after a rebuild includes
        // llvmpipe's shader compilation).
        for (int i = 0; i < warmup + 2; ++i) renderFrame();
        context().finish();
        std::vector<double> total, aoOnly, wall;
        for (int i = 0; i < frames; ++i) {
            const auto t0 = std::chrono::steady_clock::now();
            renderFrame();
            context().finish();
            wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
            const auto& times = ao().passTimesMs();
            if (times.empty()) continue;
            double sum = 0, aoSum = 0;
            for (const auto& p : times) {
                sum += p.ms;
                if (isAoPass(p.pass)) aoSum += p.ms;
            }
            total.push_back(sum);
            aoOnly.push_back(aoSum);
        }
        return {Spread::of(total), Spread::of(aoOnly), Spread::of(wall)};
    }
};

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

struct ViewData {
    std::size_t scene = 0;
    int view = 0;
    bool fit = false;
    int width = 0, height = 0;
    std::vector<std::uint8_t> covered;
    std::map<int, RadiusData> radius;
    json info;
};

struct Result {
    std::string scene;
    int view = 0;
    bool fit = false;
    int width = 0;
    std::string family, settings;
    Config config;
    Timing t;
    reference::AoMetrics m;       // against the reference
    double vsLimitDb = 0;         // PSNR sRGB against the view's best-T limit
    double limitInfDb = 0, limitBestDb = 0;
};

std::vector<int> chosenRadii(const Options& o, std::size_t count) {
    if (o.quick) return {int(count / 2)};
    std::vector<int> r;
    for (int i = 0; i < int(count); ++i) r.push_back(i);
    return r;
}

void setView(Bench& bench, const LoadedScene& s, const SceneDef::View& v) {
    bench.resetScene();
    CSceneNode& node = bench.scene().root().addChild("model");
    node.setRotation(glm::angleAxis(glm::radians(s.def.rotateX), glm::vec3(1, 0, 0)));
    node.addEntity({.mesh = s.mesh});
    bench.scene().update(0.0);
    bench.camera().setPerspective(glm::radians(s.def.fov), s.framing.nearPlane, s.framing.farPlane);
    bench.camera().lookAt(v.eye, v.target);
}

// Phase 1 for one view at the bench's size: G-buffer, references and (withLimit) the
// screen-space limits for `radii`.
ViewData integrate(Bench& bench, const Options& o, const LoadedScene& s, std::size_t sceneIndex, int vi,
                   const std::vector<int>& radii, bool withLimit) {
    const int w = int(bench.width()), h = int(bench.height());
    const std::string tag = s.def.name + " v" + std::to_string(vi) + " " + std::to_string(w) + "x" + std::to_string(h);
    const SceneDef::View& v = s.def.views[std::size_t(vi)];
    setView(bench, s, v);
    bench.run(AOSettings{.method = AOMethod::SSAO}, 0, 1);   // one frame for the G-buffer
    const EyeGeometry geo = gatherEyeGeometry(bench.scene(), bench.camera().viewDouble());
    const reference::ReferenceScene rs(geo.xyz, geo.indices);
    const GBufferReadback readback = readGBuffer(bench.device(), bench.ao(), bench.camera(), w, h);
    SampleStats stats;
    const reference::GBufferSamples samples = gbufferSamples(readback, rs, &stats);
    progress("[" + tag + "] " + std::to_string(stats.covered) + " covered pixels, " + std::to_string(stats.rayNormals) +
             " ray-cast normals, " + std::to_string(stats.fallbackNormals) + " fallbacks, " + std::to_string(stats.depthMismatch) +
             " depth mismatches");
    if (stats.covered == 0) throw Error(tag, "the view sees nothing");
    ViewData d{sceneIndex, vi, v.fit, w, h, samples.covered, {}, {}};
    json refJson = json::array();
    for (int ri : radii) {
        reference::ReferenceOptions ro;
        ro.radius = s.radii[std::size_t(ri)];
        ro.minRays = o.minRays;
        ro.maxRays = o.maxRays;
        ro.targetStdError = o.targetError;
        ro.threads = o.threads;
        ro.cacheDir = o.cacheDir;
        int lastPct = -1;
        ro.progress = [&](float f) {
            const int pct = int(f * 100);
            if (pct / 10 != lastPct / 10) {
                std::cerr << "\r[" << tag << "] reference r" << ri << " " << pct << "%   " << std::flush;
                lastPct = pct;
            }
            return true;
        };
        RadiusData rd;
        rd.ref = reference::computeReferenceAO(rs, samples, ro);
        std::cerr << "\r";
        if (withLimit) {
            reference::ScreenSpaceLimitOptions lo;
            lo.radius = ro.radius;
            for (float f : kThicknessFactors) lo.thicknesses.push_back(f * ro.radius);
            lo.raysPerPixel = rd.ref.rays;
            lo.maxRays = o.limitRays;
            lo.originOffset = ro.originOffset;
            lo.seed = ro.seed;
            lo.cacheDir = o.cacheDir;
            rd.limit = reference::computeScreenSpaceLimit(samples, {.scale = readback.scale, .ortho = readback.ortho}, lo);
            rd.limitInfDb = reference::compareAO(rd.limit.infinite, rd.ref.ao, samples.covered, w, h).psnrSrgbVisibility;
            for (const auto& layer : rd.limit.finite)
                rd.limitDb.push_back(reference::compareAO(layer, rd.ref.ao, samples.covered, w, h).psnrSrgbVisibility);
            rd.bestT = std::size_t(std::max_element(rd.limitDb.begin(), rd.limitDb.end()) - rd.limitDb.begin());
        }
        double meanAo = 0, meanErr = 0;
        for (std::size_t i = 0; i < rd.ref.ao.size(); ++i)
            if (samples.covered[i]) meanAo += rd.ref.ao[i], meanErr += rd.ref.stdError[i];
        meanAo /= double(stats.covered);
        meanErr /= double(stats.covered);
        progress("[" + tag + "] r" + std::to_string(ri) + " (radius " + fmt(ro.radius, 3) + "): reference " +
                 (rd.ref.fromCache ? "from cache" : fmt(rd.ref.seconds, 1) + " s") + ", mean AO " + fmt(meanAo, 3) +
                 (!withLimit ? std::string()
                             : "; screen-space limit " + (rd.limit.fromCache ? "from cache" : fmt(rd.limit.seconds, 1) + " s") + ", " +
                                   fmt(rd.limitInfDb) + " dB at T=inf, " + fmt(rd.bestDb()) + " dB at T=" + fmt(kThicknessFactors[rd.bestT], 1) + "R"));
        const std::string base = s.def.name + "-v" + std::to_string(vi) + "-r" + std::to_string(ri) + (w == o.width && h == o.height ? "" : "-" + std::to_string(w));
        reference::writeVisibilityImage(o.out / "heatmaps" / (base + "-reference.png"), flipRows(rd.ref.ao, w, h),
                                        flipRows(samples.covered, w, h), w, h);
        json refInfo = {{"radiusIndex", ri}, {"radius", ro.radius}, {"seconds", rd.ref.seconds}, {"fromCache", rd.ref.fromCache},
                        {"totalRays", rd.ref.totalRays}, {"meanAO", meanAo}, {"meanStdError", meanErr},
                        {"invalidPixels", rd.ref.invalidPixels}};
        if (withLimit) {
            reference::writeVisibilityImage(o.out / "heatmaps" / (base + "-limit.png"), flipRows(rd.bestLimit(), w, h),
                                            flipRows(samples.covered, w, h), w, h);
            refInfo["limit"] = {{"thicknessFactors", kThicknessFactors}, {"psnrSrgbInfinite", num(rd.limitInfDb)},
                                {"psnrSrgb", rd.limitDb}, {"bestThicknessFactor", kThicknessFactors[rd.bestT]},
                                {"seconds", rd.limit.seconds}, {"fromCache", rd.limit.fromCache}};
        }
        refJson.push_back(refInfo);
        d.radius.emplace(ri, std::move(rd));
    }
    d.info = {{"scene", s.def.name}, {"view", vi}, {"use", v.fit ? "fit" : "test"}, {"width", w}, {"height", h},
              {"eye", {v.eye.x, v.eye.y, v.eye.z}}, {"target", {v.target.x, v.target.y, v.target.z}},
              {"coveredPixels", stats.covered}, {"rayNormals", stats.rayNormals}, {"fallbackNormals", stats.fallbackNormals},
              {"depthMismatch", stats.depthMismatch}, {"references", refJson}};
    return d;
}

json metricsJson(const reference::AoMetrics& m) {
    return {{"pixels", m.pixels}, {"nanPixels", m.nanPixels}, {"psnrSrgbVisibility", num(m.psnrSrgbVisibility)},
            {"psnrLinear", num(m.psnrLinear)}, {"mae", m.mae}, {"rmse", m.rmse}, {"bias", m.bias},
            {"maxAbsError", m.maxAbsError}, {"ssim", m.ssim}};
}

// Mean over results of one method + setting (one row of the report's tables).
struct Agg {
    std::string family, settings;
    std::size_t familyIndex = 0;
    int radiusIndex = 0;
    int n = 0;
    double ms = 0, msMin = 0, msMax = 0, aoMs = 0, psnr = 0, psnrLin = 0, mae = 0, rmse = 0, bias = 0, ssim = 0;
    double limitInf = 0, limitBest = 0, vsLimit = 0;
    bool pareto = false;
    Config config;
};

std::vector<Agg> aggregate(const std::vector<Result>& results, bool fitViews) {
    std::vector<Agg> agg;
    std::map<std::string, std::size_t> index;
    for (const Result& r : results) {
        if (r.fit != fitViews) continue;
        const std::string key = r.family + " | " + r.settings;
        auto it = index.find(key);
        if (it == index.end()) {
            it = index.emplace(key, agg.size()).first;
            agg.push_back({r.family, r.settings, r.config.family, r.config.radiusIndex});
            agg.back().config = r.config;
        }
        Agg& a = agg[it->second];
        ++a.n;
        a.ms += r.t.ms.median, a.msMin += r.t.ms.min, a.msMax += r.t.ms.max, a.aoMs += r.t.aoMs.median;
        a.psnr += capped(r.m.psnrSrgbVisibility), a.psnrLin += capped(r.m.psnrLinear);
        a.mae += r.m.mae, a.rmse += r.m.rmse, a.bias += r.m.bias, a.ssim += r.m.ssim;
        a.limitInf += capped(r.limitInfDb), a.limitBest += capped(r.limitBestDb), a.vsLimit += capped(r.vsLimitDb);
    }
    for (Agg& a : agg) {
        const double n = a.n;
        for (double* v : {&a.ms, &a.msMin, &a.msMax, &a.aoMs, &a.psnr, &a.psnrLin, &a.mae, &a.rmse, &a.bias, &a.ssim, &a.limitInf,
                          &a.limitBest, &a.vsLimit})
            *v /= n;
    }
    std::vector<std::size_t> order(agg.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return agg[a].ms != agg[b].ms ? agg[a].ms < agg[b].ms : agg[a].psnr > agg[b].psnr;
    });
    double best = -INFINITY;
    for (std::size_t i : order)
        if (agg[i].psnr > best) {
            agg[i].pareto = true;
            best = agg[i].psnr;
        }
    return agg;
}

// The row of family `fi` with the highest mean PSNR (optionally at one radius).
const Agg* bestOf(const std::vector<Agg>& agg, std::size_t fi, int radiusIndex = -1) {
    const Agg* best = nullptr;
    for (const Agg& a : agg)
        if (a.familyIndex == fi && (radiusIndex < 0 || a.radiusIndex == radiusIndex) && (!best || a.psnr > best->psnr)) best = &a;
    return best;
}

std::string gridText(const std::vector<float>& g) {
    std::string s = "{";
    for (std::size_t i = 0; i < g.size(); ++i) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", double(g[i]));
        s += (i ? ", " : "") + std::string(buf);
    }
    return s + "}";
}

// The temporal table's settings: accumulation on, whatever the method's default.
AOSettings withTemporal(AOSettings s) {
    s.temporal = true;
    return s;
}


int runAll(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    const ViewSet set = loadViewSet(o.viewsFile);
    const std::vector<float>& fractions = set.radiusFractions;
    // The baseline is read and checked before any work, so a comparison that cannot be made
    // costs nothing.
    std::optional<BaselineRun> baseline;
    if (!o.baseline.empty()) {
        baseline = loadBaseline(o.baseline);
        const std::vector<double> radii(fractions.begin(), fractions.end());
        if (auto why = baselineMismatch(*baseline, {o.warmup, o.frames, radii})) throw UsageError("--baseline: " + *why);
    }
    std::vector<SceneDef> chosen;
    for (const auto& name : o.scenes) {
        auto it = std::find_if(set.scenes.begin(), set.scenes.end(), [&](const SceneDef& d) { return d.name == name; });
        if (it == set.scenes.end()) throw UsageError("unknown scene '" + name + "' (not in " + o.viewsFile.string() + ")");
        SceneDef d = *it;
        if (o.views > 0 && int(d.views.size()) > o.views) d.views.resize(std::size_t(o.views));
        if (d.views.empty()) throw Error(d.name, "no views in " + o.viewsFile.string());
        chosen.push_back(d);
    }
    // Without a fitting view among those chosen, the first view is the fit's, and says so.
    bool anyFit = false;
    for (const SceneDef& d : chosen)
        for (const auto& v : d.views) anyFit |= v.fit;
    if (!anyFit) {
        chosen.front().views.front().fit = true;
        progress("no fitting view among those chosen: fitting on " + chosen.front().name + " view 0");
    }
    const std::vector<int> radiusIndices = chosenRadii(o, fractions.size());
    const int midRadius = int(fractions.size() / 2);
    const bool targets = o.targetWidth > 0 && !o.fitOnly;

    fs::create_directories(o.cacheDir);
    fs::create_directories(o.out / "heatmaps");
    const std::vector<Family> fams = families(o.quick);

    registerBuiltinBackends();
    Bench bench(o.width, o.height);
    const render::DeviceInfo gl = bench.device().info();
    const std::string renderer = gl.renderer + ", OpenGL " + gl.version + " on EGL";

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

    // ---- phase 1: integrate every reference and limit (CPU), before anything is timed ----
    const auto phase1 = std::chrono::steady_clock::now();
    std::vector<ViewData> views, targetViews;
    for (std::size_t si = 0; si < scenes.size(); ++si)
        for (int vi = 0; vi < int(scenes[si].def.views.size()); ++vi) {
            const bool fit = scenes[si].def.views[std::size_t(vi)].fit;
            if (o.fitOnly && !fit) continue;
            views.push_back(integrate(bench, o, scenes[si], si, vi, o.fitOnly ? std::vector<int>{midRadius} : radiusIndices, !o.fitOnly));
        }
    if (targets) {
        bench.resize(std::uint32_t(o.targetWidth), std::uint32_t(o.targetHeight));
        for (std::size_t si = 0; si < scenes.size(); ++si)
            for (int vi = 0; vi < int(scenes[si].def.views.size()); ++vi)
                if (!scenes[si].def.views[std::size_t(vi)].fit) targetViews.push_back(integrate(bench, o, scenes[si], si, vi, {midRadius}, false));
        bench.resize(std::uint32_t(o.width), std::uint32_t(o.height));
    }
    const double integrateSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - phase1).count();
    progress("integrated " + std::to_string(views.size() + targetViews.size()) + " views in " + fmt(integrateSeconds, 0) + " s");
    if (o.integrateOnly) return 0;

    auto evaluate = [&](const ViewData& v, const AOSettings& s, int ri, int warmup, int frames, std::vector<float>* keep) {
        const Timing t = bench.run(s, warmup, frames);
        std::vector<float> est = readOcclusion(bench.device(), bench.ao(), v.width, v.height);
        const RadiusData& rd = v.radius.at(ri);
        Result r;
        r.scene = scenes[v.scene].def.name;
        r.view = v.view;
        r.fit = v.fit;
        r.width = v.width;
        r.t = t;
        r.m = reference::compareAO(est, rd.ref.ao, v.covered, v.width, v.height);
        r.vsLimitDb = rd.hasLimit() ? reference::compareAO(est, rd.bestLimit(), v.covered, v.width, v.height).psnrSrgbVisibility : NAN;
        r.limitInfDb = rd.limitInfDb;
        r.limitBestDb = rd.bestDb();
        if (keep) *keep = std::move(est);
        return r;
    };
    auto show = [&](const ViewData& v) { setView(bench, scenes[v.scene], scenes[v.scene].def.views[std::size_t(v.view)]); };

    // ---- phase 2: the fit, on the fitting views only ----------------------------------
    std::vector<const ViewData*> fitViews;
    for (const ViewData& v : views)
        if (v.fit) fitViews.push_back(&v);
    // [family][point][strength]: the sum over fitting views of each view's mean squared error
    // of sRGB visibility. The fit maximises the PSNR of their mean, not the mean of their dB:
    // a mean of dB is ruled by the views with least occlusion (a view the method cannot miss
    // by much scores high whatever it does), and drove methods towards no occlusion at all.
    std::vector<std::vector<std::vector<double>>> fitScores(fams.size());
    for (std::size_t fi = 0; fi < fams.size(); ++fi)
        fitScores[fi].assign(gridPoints(fams[fi]).size(), std::vector<double>(fams[fi].strengthGrid.size(), 0.0));
    json fitViewList = json::array();
    for (const ViewData* v : fitViews) {
        show(*v);
        const std::string tag = scenes[v->scene].def.name + " v" + std::to_string(v->view);
        fitViewList.push_back({{"scene", scenes[v->scene].def.name}, {"view", v->view}});
        progress("[" + tag + "] fitting (fitting view)");
        const float radius = scenes[v->scene].radii[std::size_t(midRadius)];
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            const Family& f = fams[fi];
            const auto points = gridPoints(f);
            for (std::size_t pi = 0; pi < points.size(); ++pi)
                for (std::size_t si = 0; si < f.strengthGrid.size(); ++si) {
                    AOSettings s = f.base;
                    s.samples = f.samples[f.samples.size() / 2];
                    s.radius = radius;
                    s.strength = f.strengthGrid[si];
                    for (std::size_t p = 0; p < f.fitted.size(); ++p) s.set(f.fitted[p]->key, points[pi][p]);
                    fitScores[fi][pi][si] += std::pow(10.0, -capped(evaluate(*v, s, midRadius, 1, 1, nullptr).m.psnrSrgbVisibility) / 10.0);
                }
        }
    }
    std::vector<AOSettings> fitted;
    std::vector<double> fitDb;
    std::vector<CaseFit> caseFits;
    json fitJson = {{"views", fitViewList}, {"radiusIndex", midRadius}, {"criterion", "max PSNR of sRGB visibility of the fitting views' mean squared error"},
                    {"methods", json::object()}};
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Family& f = fams[fi];
        const auto points = gridPoints(f);
        std::size_t bp = 0, bs = 0;
        for (std::size_t pi = 0; pi < points.size(); ++pi)
            for (std::size_t si = 0; si < f.strengthGrid.size(); ++si)
                if (fitScores[fi][pi][si] < fitScores[fi][bp][bs]) bp = pi, bs = si;
        AOSettings s = f.base;
        s.strength = f.strengthGrid[bs];
        CaseFit cf{f.key, s.strength, {}};
        json mj = {{"samples", f.samples[f.samples.size() / 2]}, {"blur", false}, {"strengthGrid", f.strengthGrid}, {"strength", s.strength},
                   {"evaluations", points.size() * f.strengthGrid.size() * fitViews.size()}};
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
        fitJson["methods"][f.key] = mj;
        fitted.push_back(s);
        fitDb.push_back(db);
        caseFits.push_back(cf);
        progress("fit " + f.key + ": strength " + fmt(s.strength, 4) + found + " -> mean " + fmt(db) + " dB (PSNR of the mean MSE) over " +
                 std::to_string(fitViews.size()) + " fitting views");
    }
    const json fittedDefaults = fittedDefaultsJson(caseFits, o.command);
    {
        std::ofstream out(o.out / "fitted-defaults.json");
        out << fittedDefaults.dump(1) << "\n";
        if (!out) throw Error((o.out / "fitted-defaults.json").string(), "cannot write");
    }
    const std::vector<std::string> changes = codeChangesFor(fittedDefaults);
    progress(changes.empty() ? "the code's defaults are the fitted values" : "to make the fitted values the code's defaults:");
    for (const std::string& c : changes) progress("  " + c);
    if (o.fitOnly) {
        progress("wrote " + (o.out / "fitted-defaults.json").string() + " (copy it to docs/tradeoff/ with the code changes above)");
        return 0;
    }

    // ---- phase 3: the sweep, timed ----------------------------------------------------
    std::vector<Result> results;
    for (const ViewData& v : views) {
        show(v);
        const std::string tag = scenes[v.scene].def.name + " v" + std::to_string(v.view);
        const std::vector<float>& radii = scenes[v.scene].radii;
        std::vector<Config> configs;
        for (std::size_t fi = 0; fi < fams.size(); ++fi)
            for (int spl : fams[fi].samples)
                for (int ri : radiusIndices)
                    for (bool blur : {false, true})
                        for (int variant = 0; variant < 4; ++variant) {
                            const bool fp32 = variant & 1, half = variant & 2;
                            if (variant != 0 && ri != midRadius) continue;   // precision/resolution at the middle radius
                            Config c{fi, fitted[fi], ri};
                            c.s.samples = spl;
                            c.s.radius = radii[std::size_t(ri)];
                            c.s.blur = blur;
                            c.s.fp32 = fp32;
                            c.s.halfResolution = half;
                            configs.push_back(c);
                        }
        std::vector<double> bestPsnr(fams.size(), -INFINITY);
        std::vector<std::vector<float>> bestImage(fams.size());
        std::vector<int> bestRadius(fams.size(), midRadius);
        for (std::size_t ci = 0; ci < configs.size(); ++ci) {
            const Config& c = configs[ci];
            std::vector<float> img;
            Result r = evaluate(v, c.s, c.radiusIndex, o.warmup, o.frames, &img);
            r.family = fams[c.family].key;
            r.settings = c.label();
            r.config = c;
            if (r.m.psnrSrgbVisibility > bestPsnr[c.family]) {
                bestPsnr[c.family] = r.m.psnrSrgbVisibility;
                bestImage[c.family] = std::move(img);
                bestRadius[c.family] = c.radiusIndex;
            }
            results.push_back(std::move(r));
            std::cerr << "\r[" << tag << "] sweep " << (ci + 1) << "/" << configs.size() << "   " << std::flush;
        }
        std::cerr << "\r";
        progress("[" + tag + "] swept " + std::to_string(configs.size()) + " settings");
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            if (bestImage[fi].empty()) continue;
            const auto& ref = v.radius.at(bestRadius[fi]).ref;
            reference::writeErrorHeatMap(o.out / "heatmaps" / (scenes[v.scene].def.name + "-v" + std::to_string(v.view) + "-" + fams[fi].key + ".png"),
                                         flipRows(bestImage[fi], v.width, v.height), flipRows(ref.ao, v.width, v.height),
                                         flipRows(v.covered, v.width, v.height), v.width, v.height, 0.25f);
        }
    }
    const std::vector<Agg> agg = aggregate(results, false), aggFit = aggregate(results, true);

    // ---- phase 4: target cells: each method's best r1 setting at the target size --------
    std::vector<Result> targetResults;
    if (targets && !targetViews.empty()) {
        bench.resize(std::uint32_t(o.targetWidth), std::uint32_t(o.targetHeight));
        for (const ViewData& v : targetViews) {
            show(v);
            for (std::size_t fi = 0; fi < fams.size(); ++fi) {
                const Agg* best = bestOf(agg, fi, midRadius);
                if (!best) continue;
                AOSettings s = best->config.s;
                s.radius = scenes[v.scene].radii[std::size_t(midRadius)];
                Result r = evaluate(v, s, midRadius, o.warmup, o.frames, nullptr);
                r.family = fams[fi].key;
                r.settings = best->settings;
                r.config = best->config;
                targetResults.push_back(std::move(r));
            }
            progress("[" + scenes[v.scene].def.name + " v" + std::to_string(v.view) + "] target cells at " + std::to_string(v.width) + "x" +
                     std::to_string(v.height));
        }
        bench.resize(std::uint32_t(o.width), std::uint32_t(o.height));
    }

    // ---- phase 5: temporal: dB after k still frames, test views, r1 ---------------------
    const std::vector<int> temporalFrames = o.quick ? std::vector<int>{1, 2, 4} : kTemporalFrames;
    std::vector<std::vector<double>> temporalDb(fams.size(), std::vector<double>(temporalFrames.size(), 0.0));
    int temporalViews = 0;
    for (const ViewData& v : views) {
        if (v.fit || !v.radius.count(midRadius)) continue;
        show(v);
        ++temporalViews;
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            const Agg* best = bestOf(agg, fi, midRadius);
            AOSettings s = withTemporal(best ? best->config.s : fitted[fi]);
            s.radius = scenes[v.scene].radii[std::size_t(midRadius)];
            for (std::size_t k = 0; k < temporalFrames.size(); ++k) {
                // render() starts the history afresh: this reads exactly k accumulated frames.
                bench.render(s, 0.0, temporalFrames[k]);
                const std::vector<float> est = readOcclusion(bench.device(), bench.ao(), v.width, v.height);
                temporalDb[fi][k] += capped(reference::compareAO(est, v.radius.at(midRadius).ref.ao, v.covered, v.width, v.height).psnrSrgbVisibility);
            }
        }
    }
    for (auto& row : temporalDb)
        for (double& d : row) d = temporalViews ? d / temporalViews : NAN;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // ---- tradeoff.json -------------------------------------------------------------------
    auto resultJson = [&](const Result& r) {
        return json{{"scene", r.scene}, {"view", r.view}, {"use", r.fit ? "fit" : "test"}, {"width", r.width}, {"method", r.family},
                    {"settings", r.settings}, {"samples", r.config.s.samples}, {"blur", r.config.s.blur}, {"fp32", r.config.s.fp32},
                    {"halfResolution", r.config.s.halfResolution}, {"radiusIndex", r.config.radiusIndex}, {"radius", r.config.s.radius},
                    {"strength", r.config.s.strength}, {"parameters", r.config.s.parameters}, {"gpuMs", r.t.ms.toJson()},
                    {"aoMs", r.t.aoMs.toJson()}, {"wallMs", r.t.wallMs.toJson()}, {"metrics", metricsJson(r.m)},
                    {"psnrSrgbVsLimit", num(r.vsLimitDb)}, {"limitPsnrSrgbInfinite", num(r.limitInfDb)},
                    {"limitPsnrSrgbBestT", num(r.limitBestDb)}};
    };
    json jr = json::array(), jt = json::array();
    for (const Result& r : results) jr.push_back(resultJson(r));
    for (const Result& r : targetResults) jt.push_back(resultJson(r));
    auto aggJson = [](const std::vector<Agg>& a) {
        json out = json::array();
        for (const Agg& x : a)
            out.push_back({{"method", x.family}, {"settings", x.settings}, {"views", x.n}, {"gpuMs", x.ms}, {"gpuMsMin", x.msMin},
                           {"gpuMsMax", x.msMax}, {"aoMs", x.aoMs}, {"psnrSrgbVisibility", x.psnr}, {"psnrLinear", x.psnrLin},
                           {"mae", x.mae}, {"rmse", x.rmse}, {"bias", x.bias}, {"ssim", x.ssim}, {"limitPsnrSrgbInfinite", x.limitInf},
                           {"limitPsnrSrgbBestT", x.limitBest}, {"psnrSrgbVsLimit", x.vsLimit}, {"pareto", x.pareto}});
        return out;
    };
    json viewsJson = json::array();
    for (const ViewData& v : views) viewsJson.push_back(v.info);
    for (const ViewData& v : targetViews) viewsJson.push_back(v.info);
    json temporalJson = {{"frames", temporalFrames}, {"views", temporalViews}, {"methods", json::object()}};
    for (std::size_t fi = 0; fi < fams.size(); ++fi) temporalJson["methods"][fams[fi].key] = temporalDb[fi];
    std::optional<BaselineComparison> against;
    if (baseline) against = compareWithBaseline(*baseline, measurementsOf({&jr, &jt}));
    json root = {{"tool", "rtgi-tradeoff"}, {"command", o.command},
                 {"machine", {{"cpu", cpuModel()}, {"hardwareThreads", std::thread::hardware_concurrency()}, {"renderer", renderer}}},
                 {"options", {{"width", o.width}, {"height", o.height}, {"targetWidth", o.targetWidth}, {"targetHeight", o.targetHeight},
                              {"quick", o.quick}, {"minRays", o.minRays}, {"maxRays", o.maxRays}, {"limitRays", o.limitRays}, {"targetStdError", o.targetError},
                              {"warmupFrames", o.warmup}, {"timedFrames", o.frames}, {"radiusFractions", fractions},
                              {"thicknessFactors", kThicknessFactors}}},
                 {"split", set.splitReason}, {"seconds", seconds}, {"integrateSeconds", integrateSeconds}, {"fit", fitJson},
                 {"fittedDefaults", fittedDefaults}, {"views", viewsJson}, {"results", jr}, {"targetResults", jt},
                 {"aggregate", aggJson(agg)}, {"aggregateFitViews", aggJson(aggFit)}, {"temporal", temporalJson}};
    if (against) root["baseline"] = baselineJson(*against);
    {
        std::ofstream out(o.out / "tradeoff.json");
        out << root.dump(1) << "\n";
        if (!out) throw Error((o.out / "tradeoff.json").string(), "cannot write");
    }

    // The screen-space limit over the test views at r1, for the plot and the tables.
    double limitInfMean = 0, limitBestMean = 0;
    int limitViews = 0;
    for (const ViewData& v : views)
        if (!v.fit && v.radius.count(midRadius)) {
            limitInfMean += capped(v.radius.at(midRadius).limitInfDb);
            limitBestMean += capped(v.radius.at(midRadius).bestDb());
            ++limitViews;
        }
    if (limitViews) limitInfMean /= limitViews, limitBestMean /= limitViews;

    // ---- tradeoff.png ----------------------------------------------------------------------
    {
        PlotSpec spec;
        spec.title = "AO error against GPU time: mean over the " + std::to_string(limitViews) + " test views, " + std::to_string(o.width) + "x" +
                     std::to_string(o.height);
        spec.xLabel = "GPU time a frame, all passes (ms, log scale)";
        spec.yLabel = "PSNR of sRGB visibility against the reference (dB)";
        for (const Family& f : fams) spec.series.push_back(f.key);
        if (limitViews) {
            spec.lines.push_back({limitBestMean, "screen-space limit, best T (r" + std::to_string(midRadius) + "): " + fmt(limitBestMean, 1) + " dB"});
            spec.lines.push_back({limitInfMean, "screen-space limit, T = inf (r" + std::to_string(midRadius) + "): " + fmt(limitInfMean, 1) + " dB"});
        }
        spec.font = CResourceManager().resolve(ResourceKind::Font, "DejaVuSans.ttf");
        std::vector<PlotPoint> pts;
        for (const Agg& a : agg) pts.push_back({a.ms, a.psnr, int(a.familyIndex), a.pareto});
        const PlotImage plot = drawScatter(pts, spec);
        reference::writeImage8(o.out / "tradeoff.png", plot.rgb, plot.width, plot.height, 3);
        std::ofstream labels(o.out / "tradeoff-plot-labels.txt");
        for (const PlotText& t : plot.texts) labels << t.x << " " << t.y << " " << t.width << " " << t.height << " " << t.text << "\n";
    }

    // ---- tradeoff.md -----------------------------------------------------------------------
    std::ostringstream md;
    md << "# AO speed and accuracy\n\n";
    md << "Produced by `" << o.command << "` in " << fmt(seconds / 60.0, 1) << " minutes (" << fmt(integrateSeconds / 60.0, 1)
       << " of them integrating references and limits, before any timing) on " << cpuModel() << " (" << std::thread::hardware_concurrency()
       << " hardware threads), " << renderer << ", " << o.width << "x" << o.height << ".\n\n";
    md << "Reference: ray-traced AO of the same eye-space triangles, pixels and geometric normals as the GPU frame (cosine-weighted rays "
       << "of length = AO radius, " << o.minRays << " to " << o.maxRays << " rays a pixel, target standard error " << o.targetError
       << "). Screen-space limit (engine/reference/ScreenSpaceLimit.h): the very same rays marched at pixel resolution against the "
       << "G-buffer's depth as a height field of thickness T (the first " << (o.limitRays > 0 ? std::to_string(o.limitRays) : std::string("all"))
       << " of each pixel's rays; fewer rays than the reference add their own noise, a floor under the limit's error), T = infinity and T = {";
    for (std::size_t i = 0; i < kThicknessFactors.size(); ++i) md << (i ? ", " : "") << fmt(kThicknessFactors[i], 1);
    md << "} x radius (the best per view is reported), depth bias half a pixel: what no screen-space method can recover is the limit's "
       << "error against the reference; a method's own error is its error against the limit (`vs limit`).\n\n";
    md << "GPU time: median (min–max) over " << o.frames << " frames (after " << o.warmup << " warm-up frames) of the sum of the timer "
       << "queries of every pass; `AO ms` is every pass but the G-buffer and the composite (the technique's, the blur, any denoise). "
       << "Timing runs after every reference and limit is integrated, with no reference thread alive. Radii: ";
    for (std::size_t i = 0; i < fractions.size(); ++i) md << (i ? ", " : "") << "r" << i << " = " << fractions[i];
    md << " of each scene's bounding-box diagonal. Metrics as engine/reference/Metrics.h (PSNR sRGB: of sRGB-encoded visibility, "
       << "XeGTAO's protocol; bias > 0 over-occludes).\n\n";
    md << "**Split.** " << set.splitReason << " Fitting views here: ";
    {
        bool first = true;
        for (const ViewData& v : views)
            if (v.fit) md << (first ? "" : ", ") << scenes[v.scene].def.name << " " << v.view, first = false;
        md << ". Every table below is over the test views unless it says otherwise.\n\n";
    }
    if (against) {
        md << baselineMarkdown(*against);
        progress("against " + against->file + ": " + std::to_string(against->matched) + " measurements in both, " +
                 std::to_string(against->loss) + " worse by more than " + fmt(BaselineComparison::kSmallLossDb) + " dB, " +
                 std::to_string(against->smallLoss) + " by less");
    }

    md << "## Screen-space limit per view\n\n";
    md << "| scene | view | use | radius | limit dB (T∞ / best T) | best T (x radius) |\n|---|---|---|---|---|---|\n";
    for (const ViewData& v : views)
        for (const auto& [ri, rd] : v.radius)
            md << "| " << scenes[v.scene].def.name << " | " << v.view << " | " << (v.fit ? "fit" : "test") << " | r" << ri << " | "
               << fmt(capped(rd.limitInfDb)) << " / " << fmt(capped(rd.bestDb())) << " | " << fmt(kThicknessFactors[rd.bestT], 1) << " |\n";

    md << "\n## Fit of each method's free parameters\n\n";
    md << "Fitted on the " << fitViews.size() << " fitting views at radius r" << midRadius << ", without blur, fp16, full resolution, by "
       << "exhaustive grid search maximising the PSNR sRGB of the fitting views' mean squared error (a mean of their dB would be ruled by the views with least occlusion); then held fixed for every other setting, view and scene. "
       << "The fitted values are each method's defaults (fitted-defaults.json; see the last section).\n\n";
    md << "| method | samples | searched | fitted | PSNR sRGB of the fitting views' mean MSE |\n|---|---|---|---|---|\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Family& f = fams[fi];
        std::string searched = "strength " + gridText(f.strengthGrid), got = "strength " + fmt(fitted[fi].strength, 4);
        for (std::size_t p = 0; p < f.fitted.size(); ++p) {
            const std::string key(f.fitted[p]->key);
            searched += " x " + key + " " + gridText(f.grids[p]);
            got += ", " + key + " " + fmt(fitted[fi].parameter(key), 4);
        }
        md << "| " << f.key << " | " << f.samples[f.samples.size() / 2] << " | " << searched << " | " << got << " | " << fmt(fitDb[fi]) << " |\n";
    }

    auto bestTable = [&](const std::vector<Agg>& a, const char* over) {
        md << "| method | best setting | views | ms (min–max) | AO ms | PSNR sRGB | limit dB (T∞ / best T) | method vs limit dB | PSNR linear | MAE | RMSE | bias | SSIM |\n"
           << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (std::size_t fi = 0; fi < fams.size(); ++fi) {
            const Agg* b = bestOf(a, fi);
            if (!b) continue;
            md << "| " << b->family << " | " << b->settings << " | " << b->n << " " << over << " | " << fmt(b->ms) << " (" << fmt(b->msMin) << "–"
               << fmt(b->msMax) << ") | " << fmt(b->aoMs) << " | " << fmt(b->psnr) << " | " << fmt(b->limitInf) << " / " << fmt(b->limitBest)
               << " | " << fmt(b->vsLimit) << " | " << fmt(b->psnrLin) << " | " << fmt(b->mae, 4) << " | " << fmt(b->rmse, 4) << " | "
               << fmt(b->bias, 4) << " | " << fmt(b->ssim, 3) << " |\n";
        }
    };
    md << "\n## Per method: best setting (mean over the test views)\n\n";
    md << "tradeoff.png plots every setting's mean over the test views: x = GPU ms a frame (log scale), y = PSNR sRGB (dB); its legend "
       << "names each method's colour (";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) md << (fi ? ", " : "") << fams[fi].key << " " << kSeriesColourNames[fi % kSeriesColourNames.size()];
    md << "); the black line and rings mark the Pareto front; the dashed lines the mean screen-space limit at r"
       << midRadius << " (best T " << fmt(limitBestMean) << " dB, T = inf " << fmt(limitInfMean) << " dB). Limit dB is the mean over the same "
       << "views at the setting's radius.\n\n";
    bestTable(agg, "test");

    if (!targetResults.empty()) {
        md << "\n## Target cells: each method's best r" << midRadius << " setting at " << o.targetWidth << "x" << o.targetHeight << " (test views)\n\n";
        md << "The screen-space limit is integrated at the sweep's size only (its cost grows with the cube of the image side); "
           << "compare with the sweep's tables.\n\n";
        md << "| scene | view | method | settings | ms (min–max) | AO ms | PSNR sRGB | PSNR linear | SSIM |\n"
           << "|---|---|---|---|---|---|---|---|---|\n";
        for (const Result& r : targetResults)
            md << "| " << r.scene << " | " << r.view << " | " << r.family << " | " << r.settings << " | " << r.t.ms.text() << " | "
               << fmt(r.t.aoMs.median) << " | " << fmt(r.m.psnrSrgbVisibility) << " | " << fmt(r.m.psnrLinear) << " | " << fmt(r.m.ssim, 3) << " |\n";
    }

    md << "\n## Pareto set (mean over the test views; nothing else is both faster and at least as accurate)\n\n";
    md << "| method | setting | ms (min–max) | AO ms | PSNR sRGB | method vs limit dB | PSNR linear | SSIM |\n|---|---|---|---|---|---|---|---|\n";
    {
        std::vector<const Agg*> front;
        for (const Agg& a : agg)
            if (a.pareto) front.push_back(&a);
        std::sort(front.begin(), front.end(), [](const Agg* a, const Agg* b) { return a->ms < b->ms; });
        for (const Agg* a : front)
            md << "| " << a->family << " | " << a->settings << " | " << fmt(a->ms) << " (" << fmt(a->msMin) << "–" << fmt(a->msMax) << ") | "
               << fmt(a->aoMs) << " | " << fmt(a->psnr) << " | " << fmt(a->vsLimit) << " | " << fmt(a->psnrLin) << " | " << fmt(a->ssim, 3) << " |\n";
    }

    md << "\n## Temporal: PSNR sRGB after k still frames (test views, r" << midRadius << ", each method's best r" << midRadius << " setting)\n\n";
    md << "A still camera; the occlusion read after k frames of one sequence that starts from a rebuild. A method without temporal "
       << "accumulation stays flat.\n\n| method |";
    for (int k : temporalFrames) md << " k = " << k << " |";
    md << "\n|---|";
    for (std::size_t k = 0; k < temporalFrames.size(); ++k) md << "---|";
    md << "\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        md << "| " << fams[fi].key << " |";
        for (double d : temporalDb[fi]) md << " " << fmt(d) << " |";
        md << "\n";
    }

    md << "\n## Fitting views (listed apart: the fit saw them)\n\n";
    bestTable(aggFit, "fit");

    md << "\n## Every measurement\n\n";
    md << "| scene | view | use | method | settings | ms (min–max) | AO ms | PSNR sRGB | vs limit dB | PSNR linear | MAE | RMSE | bias | SSIM |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : results)
        md << "| " << r.scene << " | " << r.view << " | " << (r.fit ? "fit" : "test") << " | " << r.family << " | " << r.settings << " (radius "
           << fmt(r.config.s.radius, 3) << ") | " << r.t.ms.text() << " | " << fmt(r.t.aoMs.median) << " | " << fmt(r.m.psnrSrgbVisibility) << " | "
           << fmt(r.vsLimitDb) << " | " << fmt(r.m.psnrLinear) << " | " << fmt(r.m.mae, 4) << " | " << fmt(r.m.rmse, 4) << " | "
           << fmt(r.m.bias, 4) << " | " << fmt(r.m.ssim, 3) << " |\n";

    md << "\n## Fitted values into the code\n\n";
    md << "This run wrote fitted-defaults.json. Copy it to docs/tradeoff/fitted-defaults.json; tests/tradeoff "
       << "(TradeoffFittedDefaults) then fails until the code holds it. ";
    if (changes.empty()) {
        md << "The code already holds these values.\n";
    } else {
        md << "The edits it asks for:\n\n";
        for (const std::string& c : changes) md << "- " << c << "\n";
    }
    {
        std::ofstream out(o.out / "tradeoff.md");
        out << md.str();
        if (!out) throw Error((o.out / "tradeoff.md").string(), "cannot write");
    }
    progress("wrote " + (o.out / "tradeoff.md").string() + ", tradeoff.json, tradeoff.png, fitted-defaults.json, heatmaps/ in " + fmt(seconds, 0) + " s");
    return 0;
}

// --compare: two finished runs, nothing rendered. The comparison goes to standard output.
int compareRuns(const Options& o) {
    const BaselineRun old = loadBaseline(o.baseline);
    const BaselineRun now = loadBaseline(o.compare);
    if (auto why = baselineMismatch(old, now.options)) throw UsageError("--baseline: " + *why + " (--compare's run)");
    std::cout << "Compared: " << now.file << (now.command.empty() ? "" : " (made by `" + now.command + "`)") << "\n\n"
              << baselineMarkdown(compareWithBaseline(old, now.measurements));
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (auto exit = parse(argc, argv, options)) return *exit;
    try {
        if (!options.compare.empty()) return compareRuns(options);
        return runAll(options);
    } catch (const UsageError& e) {
        std::cerr << "rtgi-tradeoff: " << e.what() << " (see rtgi-tradeoff --help)\n";
        return cli::kUsageExit;
    } catch (const std::exception& e) {
        std::cerr << "rtgi-tradeoff: " << e.what() << "\n";
        return 1;
    }
}
