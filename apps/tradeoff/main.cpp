// rtgi-tradeoff: measured error versus GPU time of every AO method and setting, against
// the ray-traced reference of exactly what the GPU rendered (ViewReference.h).
//
//     rtgi-tradeoff --out DIR [--size WxH] [--scenes sponza,sibenik,cornell] [--views N]
//                   [--quick] [--threads N] [--min-rays N] [--max-rays N]
//
// Writes DIR/tradeoff.md, tradeoff.json, tradeoff.png, heatmaps/*.png, and caches the
// reference images in DIR/cache/. Exit codes: 0 done, 1 failure, 2 bad command line.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "BuiltinBackends.h"
#include "Plot.h"
#include "ProgramOptions.h"
#include "ViewReference.h"
#include "ao/CAORenderer.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "app/COffscreenRenderer.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "core/Numbers.h"
#include "model/ModelFactory.h"
#include "reference/HeatMap.h"
#include "reference/Metrics.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/SceneFraming.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace rtgi;
using rtgi::ao::AOMethod;
using rtgi::ao::AOSettings;

namespace {

struct Options {
    fs::path out;
    int width = 256, height = 256;
    std::vector<std::string> scenes{"sponza", "sibenik", "cornell"};
    int views = -1;   // -1: all in the file
    bool quick = false;
    int threads = 0;
    int minRays = 256, maxRays = 1024;
    float targetError = 0.01f;
    int warmup = 3, frames = 7;
    fs::path viewsFile = RTGI_TRADEOFF_VIEWS;
    fs::path scenesDir;
    std::string command;
};

struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Fills `o` from the command line; std::nullopt when there is work to do, else the exit
// code (0 after --help, 2 after a bad command line, its message printed).
std::optional<int> parse(int argc, char** argv, Options& o) {
    for (int i = 0; i < argc; ++i) o.command += (i ? " " : "") + std::string(argv[i]);
    CLI::App app{"Sweeps every AO method and setting over fixed views of Sponza, Sibenik and a Cornell\n"
                 "box, timing each on the GPU and comparing it with a ray-traced reference.",
                 "rtgi-tradeoff"};
    cli::setUp(app);
    app.footer("exit codes: 0 done, 1 failure, 2 bad command line");
    app.add_option("--out", o.out, "output folder (tradeoff.md/.json/.png, heatmaps/, cache/)")
        ->required()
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
    app.add_flag("--quick", o.quick, "middle radius only, a coarse parameter fit, fewer frames");
    app.add_option("--threads", o.threads, "reference threads (default 0 = all)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--min-rays", o.minRays, "reference rays per batch (default 256)")->type_name("N");
    app.add_option("--max-rays", o.maxRays, "reference rays at most per pixel (default 1024)")->type_name("N");
    app.add_option("--target-error", o.targetError, "reference per-pixel standard error goal (default 0.01)")
        ->check(cli::positive())
        ->type_name("E");
    app.add_option("--warmup", o.warmup, "frames before timing (default 3)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--frames", o.frames, "timed frames, median reported (default 7)")
        ->check(cli::atLeast(1))
        ->type_name("N");
    app.add_option("--views-file", o.viewsFile, "camera views (default apps/tradeoff/views.json)")->type_name("FILE");
    app.add_option("--scenes-dir", o.scenesDir, "scene folder (default $RTGI_SCENES or ../shared/scenes)")
        ->type_name("DIR");
    auto check = [&] {
        if (o.minRays < 1 || o.maxRays < o.minRays || o.maxRays > 65535)
            cli::usageError("need 1 <= --min-rays <= --max-rays <= 65535");
    };
    if (auto exit = cli::parse(app, argc, argv, check)) return exit;
    if (o.quick) {
        o.warmup = std::min(o.warmup, 2);
        o.frames = std::min(o.frames, 3);
    }
    if (o.scenesDir.empty()) {
        const char* env = std::getenv("RTGI_SCENES");
        o.scenesDir = env && *env ? fs::path(env) : fs::path(RTGI_DEFAULT_SCENES);
    }
    return std::nullopt;
}

void progress(const std::string& s) { std::cerr << s << std::endl; }

// ---- what is swept ------------------------------------------------------------------

// A method as compared (the registry's cases, ao/techniques/TechniqueRegistry.h): its own
// free parameters are fitted once (on the fit view), strength for every method and each
// technique parameter with a fit grid.
struct Family {
    std::string key;           // ssao, haao-near-square, ...
    AOSettings base;           // the method and the parameter the case fixes
    std::vector<int> samples;
    std::vector<float> strengthGrid;
    std::vector<const ao::ParameterSpec*> fitted;   // technique parameters searched ...
    std::vector<std::vector<float>> grids;          // ... over these grids
};

std::vector<Family> families(bool quick) {
    const std::vector<float> strength = quick ? std::vector<float>{0.5f, 1.0f, 2.0f}
                                              : std::vector<float>{0.0625f, 0.09f, 0.125f, 0.18f, 0.25f, 0.35f, 0.5f, 0.7f,
                                                                   1.0f, 1.4f, 2.0f, 2.8f, 4.0f};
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

struct Fitted {
    AOSettings settings;       // strength and the fitted parameters
    double psnr = 0;
    int evaluations = 0;
};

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
        std::string l = std::to_string(s.samples) + " spl, " + (s.blur ? "blur" : "no blur") + ", r" +
                        std::to_string(radiusIndex) + ", " + (s.fp32 ? "fp32" : "fp16") + ", " +
                        (s.halfResolution ? "half" : "full");
        return l;
    }
};

struct Result {
    std::string scene;
    int view = 0;
    std::string family;
    std::string settings;
    Config config;
    float radius = 0;
    double ms = 0, aoMs = 0, wallMs = 0;
    reference::AoMetrics m;
};

// ---- one scene on the GPU -----------------------------------------------------------

struct SceneDef {
    std::string name, file;
    float fov = 60;
    float rotateX = 0;   // degrees about +x applied to the model (z-up files)
    struct View {
        glm::vec3 eye, target;
    };
    std::vector<View> views;
};

// The tool's renderer, plus the timing of a setting on the current view.
// GL on EGL without debug checks: the timings are the tool's product.
struct Bench : COffscreenRenderer {
    Bench(int width, int height)
        : COffscreenRenderer({.width = std::uint32_t(width), .height = std::uint32_t(height), .debug = false,
                              .label = "tradeoff.frame"}) {}

    struct Timing {
        double ms = 0, aoMs = 0, wallMs = 0;
    };
    // Renders warm-up then timed frames; GPU times are sums of passTimesMs (all passes,
    // and the AO passes alone: everything but the G-buffer and the composite).
    Timing run(const AOSettings& s, int warmup, int frames) {
        ao().setSettings(s);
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
                if (p.pass != "gbuffer" && p.pass != "composite") aoSum += p.ms;
            }
            total.push_back(sum);
            aoOnly.push_back(aoSum);
        }
        return {median(total), median(aoOnly), median(wall)};
    }
};

std::vector<SceneDef> loadViews(const fs::path& file, std::vector<float>& fractions, std::string& fitScene, int& fitView) {
    std::ifstream in(file);
    if (!in) throw Error(file.string(), "cannot open the views file");
    json j;
    try {
        j = json::parse(in);
    } catch (const std::exception& e) {
        throw Error(file.string(), std::string("not JSON: ") + e.what());
    }
    fractions = j.at("radiusFractions").get<std::vector<float>>();
    fitScene = j.at("fit").at("scene").get<std::string>();
    fitView = j.at("fit").at("view").get<int>();
    std::vector<SceneDef> out;
    for (const auto& s : j.at("scenes")) {
        SceneDef d;
        d.name = s.at("name").get<std::string>();
        d.file = s.at("file").get<std::string>();
        d.fov = s.value("fovDegrees", 60.0f);
        d.rotateX = s.value("rotateXDegrees", 0.0f);
        for (const auto& v : s.at("views")) {
            auto e = v.at("eye").get<std::vector<float>>(), t = v.at("target").get<std::vector<float>>();
            if (e.size() != 3 || t.size() != 3) throw Error(file.string(), "eye/target need 3 numbers");
            d.views.push_back({{e[0], e[1], e[2]}, {t[0], t[1], t[2]}});
        }
        out.push_back(d);
    }
    return out;
}

std::string fmt(double v, int decimals = 2) { return fixed(v, decimals); }

json metricsJson(const reference::AoMetrics& m) {
    auto num = [](double v) -> json { return std::isfinite(v) ? json(v) : json(nullptr); };
    return {{"pixels", m.pixels}, {"nanPixels", m.nanPixels}, {"psnrSrgbVisibility", num(m.psnrSrgbVisibility)},
            {"psnrLinear", num(m.psnrLinear)}, {"mae", m.mae}, {"rmse", m.rmse}, {"bias", m.bias},
            {"maxAbsError", m.maxAbsError}, {"ssim", m.ssim}};
}

int runAll(const Options& o) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<float> fractions;
    std::string fitScene;
    int fitView = 0;
    std::vector<SceneDef> defs = loadViews(o.viewsFile, fractions, fitScene, fitView);
    std::vector<SceneDef> chosen;
    for (const auto& name : o.scenes) {
        auto it = std::find_if(defs.begin(), defs.end(), [&](const SceneDef& d) { return d.name == name; });
        if (it == defs.end()) throw UsageError("unknown scene '" + name + "' (not in " + o.viewsFile.string() + ")");
        SceneDef d = *it;
        if (o.views > 0 && int(d.views.size()) > o.views) d.views.resize(std::size_t(o.views));
        if (d.views.empty()) throw Error(d.name, "no views in " + o.viewsFile.string());
        chosen.push_back(d);
    }
    // The fit view: as the file says when that scene is swept, else the first view swept.
    if (std::none_of(chosen.begin(), chosen.end(), [&](const SceneDef& d) { return d.name == fitScene && fitView < int(d.views.size()); })) {
        fitScene = chosen.front().name;
        fitView = 0;
    }
    std::vector<int> radiusIndices;
    if (o.quick) radiusIndices = {int(fractions.size() / 2)};
    else
        for (int i = 0; i < int(fractions.size()); ++i) radiusIndices.push_back(i);
    const int midRadius = int(fractions.size() / 2);

    fs::create_directories(o.out / "cache");
    fs::create_directories(o.out / "heatmaps");
    const std::vector<Family> fams = families(o.quick);
    std::vector<Fitted> fitted;   // until the fit: each family at its defaults
    for (const Family& f : fams) fitted.push_back({f.base, 0, 0});
    bool fitDone = false;
    json fitJson;
    std::vector<Result> results;
    json viewsJson = json::array();

    // Fit first: the fit view's scene goes first.
    std::stable_sort(chosen.begin(), chosen.end(), [&](const SceneDef& a, const SceneDef& b) {
        return (a.name == fitScene) > (b.name == fitScene);
    });

    registerBuiltinBackends();
    Bench bench(o.width, o.height);
    // The renderer as GL reports it, so the report names the device that produced it.
    const render::DeviceInfo gl = bench.device().info();
    const std::string renderer = gl.renderer + ", OpenGL " + gl.version + " on EGL";
    for (const SceneDef& def : chosen) {
        const fs::path file = o.scenesDir / def.file;
        progress("[" + def.name + "] loading " + file.string());
        C3DModel model = loadModel(file);
        bench.resetScene();
        auto mesh = CMesh::create(bench.device(), model, def.name);
        CSceneNode& node = bench.scene().root().addChild("model");
        node.setRotation(glm::angleAxis(glm::radians(def.rotateX), glm::vec3(1, 0, 0)));
        node.addEntity({.mesh = mesh});
        bench.scene().update(0.0);
        // A quarter turn about x (the Z-up files) leaves the diagonal and the extent alone.
        const Bounds b = model.bounds();
        const SceneFraming framing = frameScene(b);
        const float diagonal = framing.diagonal;
        progress("[" + def.name + "] " + std::to_string(mesh->triangleCount()) + " triangles, bounds min (" + fmt(b.min.x) + ", " +
                 fmt(b.min.y) + ", " + fmt(b.min.z) + ") max (" + fmt(b.max.x) + ", " + fmt(b.max.y) + ", " + fmt(b.max.z) +
                 "), diagonal " + fmt(diagonal) +
                 (def.rotateX != 0 ? ", turned " + fmt(def.rotateX, 0) + " degrees about x" : ""));
        bench.camera().setPerspective(glm::radians(def.fov), framing.nearPlane, framing.farPlane);
        std::vector<float> radii;
        for (float f : fractions) radii.push_back(f * diagonal);

        for (int vi = 0; vi < int(def.views.size()); ++vi) {
            const std::string tag = def.name + " v" + std::to_string(vi);
            bench.camera().lookAt(def.views[std::size_t(vi)].eye, def.views[std::size_t(vi)].target);
            // One frame for the G-buffer; the geometry and samples are per view.
            bench.run(AOSettings{.method = AOMethod::SSAO}, 1, 1);
            const tradeoff::EyeGeometry geo = tradeoff::gatherEyeGeometry(bench.scene(), bench.camera().viewDouble());
            const reference::ReferenceScene rs(geo.xyz, geo.indices);
            tradeoff::SampleStats stats;
            const reference::GBufferSamples samples =
                tradeoff::gbufferSamples(bench.device(), bench.ao(), bench.camera(), o.width, o.height, rs, &stats);
            progress("[" + tag + "] " + std::to_string(stats.covered) + " covered pixels, " + std::to_string(stats.rayNormals) +
                     " ray-cast normals, " + std::to_string(stats.fallbackNormals) + " fallbacks, " +
                     std::to_string(stats.depthMismatch) + " depth mismatches");
            if (stats.covered == 0) throw Error(tag, "the view sees nothing");
            std::map<int, reference::ReferenceResult> refs;
            json refJson = json::array();
            for (int ri : radiusIndices) {
                reference::ReferenceOptions ro;
                ro.radius = radii[std::size_t(ri)];
                ro.minRays = o.minRays;
                ro.maxRays = o.maxRays;
                ro.targetStdError = o.targetError;
                ro.threads = o.threads;
                ro.cacheDir = o.out / "cache";
                int lastPct = -1;
                ro.progress = [&](float f) {
                    const int pct = int(f * 100);
                    if (pct / 10 != lastPct / 10) {
                        std::cerr << "\r[" << tag << "] reference r" << ri << " " << pct << "%   " << std::flush;
                        lastPct = pct;
                    }
                    return true;
                };
                reference::ReferenceResult r = reference::computeReferenceAO(rs, samples, ro);
                std::cerr << "\r";
                double meanAo = 0, meanErr = 0;
                for (std::size_t i = 0; i < r.ao.size(); ++i)
                    if (samples.covered[i]) meanAo += r.ao[i], meanErr += r.stdError[i];
                meanAo /= double(stats.covered);
                meanErr /= double(stats.covered);
                progress("[" + tag + "] reference r" + std::to_string(ri) + " (radius " + fmt(ro.radius, 3) + ") " +
                         (r.fromCache ? "from cache" : fmt(r.seconds, 1) + " s") + ", " + std::to_string(r.totalRays) +
                         " rays, mean AO " + fmt(meanAo, 3) + ", mean std error " + fmt(meanErr, 4));
                reference::writeVisibilityImage(o.out / "heatmaps" / (def.name + "-v" + std::to_string(vi) + "-r" + std::to_string(ri) + "-reference.png"),
                                                tradeoff::flipRows(r.ao, o.width, o.height), tradeoff::flipRows(samples.covered, o.width, o.height),
                                                o.width, o.height);
                refJson.push_back({{"radiusIndex", ri}, {"radius", ro.radius}, {"seconds", r.seconds}, {"fromCache", r.fromCache},
                                   {"totalRays", r.totalRays}, {"meanAO", meanAo}, {"meanStdError", meanErr},
                                   {"invalidPixels", r.invalidPixels}});
                refs.emplace(ri, std::move(r));
            }
            viewsJson.push_back({{"scene", def.name}, {"view", vi},
                                 {"eye", {def.views[std::size_t(vi)].eye.x, def.views[std::size_t(vi)].eye.y, def.views[std::size_t(vi)].eye.z}},
                                 {"target", {def.views[std::size_t(vi)].target.x, def.views[std::size_t(vi)].target.y, def.views[std::size_t(vi)].target.z}},
                                 {"coveredPixels", stats.covered}, {"rayNormals", stats.rayNormals},
                                 {"fallbackNormals", stats.fallbackNormals}, {"depthMismatch", stats.depthMismatch},
                                 {"references", refJson}});

            auto evaluate = [&](const AOSettings& s, int ri, int warmup, int frames, std::vector<float>* keep) {
                Bench::Timing t = bench.run(s, warmup, frames);
                std::vector<float> est = tradeoff::readOcclusion(bench.device(), bench.ao(), o.width, o.height);
                const auto& ref = refs.at(ri);
                reference::AoMetrics m = reference::compareAO(est, ref.ao, samples.covered, o.width, o.height);
                if (keep) *keep = std::move(est);
                return std::pair{t, m};
            };

            // ---- the fit, once, on the fit view --------------------------------------
            if (!fitDone && def.name == fitScene && vi == fitView) {
                progress("[" + tag + "] fitting each method's free parameters (PSNR sRGB, radius r" + std::to_string(midRadius) + ")");
                fitJson = {{"scene", fitScene}, {"view", fitView}, {"radiusIndex", midRadius}, {"radius", radii[std::size_t(midRadius)]},
                           {"criterion", "max PSNR of sRGB visibility"}, {"methods", json::object()}};
                for (std::size_t fi = 0; fi < fams.size(); ++fi) {
                    const Family& f = fams[fi];
                    Fitted best{f.base, -INFINITY, 0};
                    int evals = 0;
                    for (const std::vector<float>& point : gridPoints(f))
                        for (float st : f.strengthGrid) {
                            AOSettings s = f.base;
                            s.samples = f.samples[f.samples.size() / 2];
                            s.radius = radii[std::size_t(midRadius)];
                            s.strength = st;
                            for (std::size_t p = 0; p < f.fitted.size(); ++p) s.set(f.fitted[p]->key, point[p]);
                            auto [t, m] = evaluate(s, midRadius, 1, 1, nullptr);
                            ++evals;
                            if (m.psnrSrgbVisibility > best.psnr) best = {s, m.psnrSrgbVisibility, 0};
                        }
                    best.evaluations = evals;
                    fitted[fi] = best;
                    json mj = {{"samples", f.samples[f.samples.size() / 2]}, {"blur", false}, {"strengthGrid", f.strengthGrid},
                               {"strength", best.settings.strength}, {"psnrSrgbVisibility", best.psnr}, {"evaluations", evals}};
                    std::string found;
                    for (std::size_t p = 0; p < f.fitted.size(); ++p) {
                        const std::string key(f.fitted[p]->key);
                        mj[key + "Grid"] = f.grids[p];
                        mj[key] = best.settings.parameter(key);
                        found += ", " + key + " " + fmt(best.settings.parameter(key), 3);
                    }
                    fitJson["methods"][f.key] = mj;
                    progress("[" + tag + "] fit " + f.key + ": strength " + fmt(best.settings.strength) + found + " -> " +
                             fmt(best.psnr) + " dB (" + std::to_string(evals) + " evaluations)");
                }
                fitDone = true;
            }

            // ---- the sweep -------------------------------------------------------------
            std::vector<Config> configs;
            for (std::size_t fi = 0; fi < fams.size(); ++fi)
                for (int spl : fams[fi].samples)
                    for (int ri : radiusIndices)
                        for (bool blur : {false, true})
                            for (int variant = 0; variant < 4; ++variant) {
                                const bool fp32 = variant & 1, half = variant & 2;
                                if (variant != 0 && ri != midRadius) continue;   // precision/resolution at the middle radius
                                Config c;
                                c.family = fi;
                                c.radiusIndex = ri;
                                c.s = fitted[fi].settings;
                                c.s.samples = spl;
                                c.s.radius = radii[std::size_t(ri)];
                                c.s.blur = blur;
                                c.s.fp32 = fp32;
                                c.s.halfResolution = half;
                                configs.push_back(c);
                            }
            std::vector<double> bestPsnr(fams.size(), -INFINITY);
            std::vector<std::vector<float>> bestImage(fams.size());
            std::vector<std::string> bestLabel(fams.size());
            std::vector<int> bestRadius(fams.size(), midRadius);
            for (std::size_t ci = 0; ci < configs.size(); ++ci) {
                const Config& c = configs[ci];
                std::vector<float> img;
                auto [t, m] = evaluate(c.s, c.radiusIndex, o.warmup, o.frames, &img);
                Result r{def.name, vi, fams[c.family].key, c.label(), c, c.s.radius, t.ms, t.aoMs, t.wallMs, m};
                results.push_back(r);
                if (m.psnrSrgbVisibility > bestPsnr[c.family]) {
                    bestPsnr[c.family] = m.psnrSrgbVisibility;
                    bestImage[c.family] = std::move(img);
                    bestLabel[c.family] = c.label();
                    bestRadius[c.family] = c.radiusIndex;
                }
                std::cerr << "\r[" << tag << "] sweep " << (ci + 1) << "/" << configs.size() << "   " << std::flush;
            }
            std::cerr << "\r";
            progress("[" + tag + "] swept " + std::to_string(configs.size()) + " settings");
            for (std::size_t fi = 0; fi < fams.size(); ++fi) {
                if (bestImage[fi].empty()) continue;
                const auto& ref = refs.at(bestRadius[fi]);
                reference::writeErrorHeatMap(o.out / "heatmaps" / (def.name + "-v" + std::to_string(vi) + "-" + fams[fi].key + ".png"),
                                             tradeoff::flipRows(bestImage[fi], o.width, o.height), tradeoff::flipRows(ref.ao, o.width, o.height),
                                             tradeoff::flipRows(samples.covered, o.width, o.height), o.width, o.height, 0.25f);
                viewsJson.back()["best"][fams[fi].key] = {{"settings", bestLabel[fi]}, {"psnrSrgbVisibility", bestPsnr[fi]}};
            }
        }
    }

    // ---- aggregate over views: one point per method + settings -------------------------
    struct Agg {
        std::string family, settings;
        std::size_t familyIndex = 0;
        int n = 0;
        double ms = 0, aoMs = 0, psnr = 0, psnrLin = 0, mae = 0, rmse = 0, bias = 0, ssim = 0;
        bool pareto = false;
    };
    std::vector<Agg> agg;
    std::map<std::string, std::size_t> aggIndex;
    for (const Result& r : results) {
        const std::string key = r.family + " | " + r.settings;
        auto it = aggIndex.find(key);
        if (it == aggIndex.end()) {
            it = aggIndex.emplace(key, agg.size()).first;
            agg.push_back({r.family, r.settings, r.config.family});
        }
        Agg& a = agg[it->second];
        ++a.n;
        a.ms += r.ms;
        a.aoMs += r.aoMs;
        a.psnr += std::min(r.m.psnrSrgbVisibility, 99.0);
        a.psnrLin += std::min(r.m.psnrLinear, 99.0);
        a.mae += r.m.mae;
        a.rmse += r.m.rmse;
        a.bias += r.m.bias;
        a.ssim += r.m.ssim;
    }
    for (Agg& a : agg) {
        const double n = a.n;
        a.ms /= n, a.aoMs /= n, a.psnr /= n, a.psnrLin /= n, a.mae /= n, a.rmse /= n, a.bias /= n, a.ssim /= n;
    }
    {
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
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // ---- tradeoff.json -------------------------------------------------------------------
    json jr = json::array();
    for (const Result& r : results) {
        jr.push_back({{"scene", r.scene}, {"view", r.view}, {"method", r.family}, {"settings", r.settings},
                      {"samples", r.config.s.samples}, {"blur", r.config.s.blur}, {"fp32", r.config.s.fp32},
                      {"halfResolution", r.config.s.halfResolution}, {"radiusIndex", r.config.radiusIndex}, {"radius", r.radius},
                      {"strength", r.config.s.strength}, {"parameters", r.config.s.parameters},
                      {"gpuMs", std::isfinite(r.ms) ? json(r.ms) : json(nullptr)},
                      {"aoMs", std::isfinite(r.aoMs) ? json(r.aoMs) : json(nullptr)}, {"wallMs", r.wallMs},
                      {"metrics", metricsJson(r.m)}});
    }
    json ja = json::array();
    for (const Agg& a : agg)
        ja.push_back({{"method", a.family}, {"settings", a.settings}, {"views", a.n}, {"gpuMs", a.ms}, {"aoMs", a.aoMs},
                      {"psnrSrgbVisibility", a.psnr}, {"psnrLinear", a.psnrLin}, {"mae", a.mae}, {"rmse", a.rmse},
                      {"bias", a.bias}, {"ssim", a.ssim}, {"pareto", a.pareto}});
    json root = {{"tool", "rtgi-tradeoff"}, {"command", o.command},
                 {"machine", {{"cpu", cpuModel()}, {"hardwareThreads", std::thread::hardware_concurrency()}, {"renderer", renderer}}},
                 {"options", {{"width", o.width}, {"height", o.height}, {"quick", o.quick}, {"minRays", o.minRays}, {"maxRays", o.maxRays},
                              {"targetStdError", o.targetError}, {"warmupFrames", o.warmup}, {"timedFrames", o.frames},
                              {"radiusFractions", fractions}}},
                 {"seconds", seconds}, {"fit", fitJson}, {"views", viewsJson}, {"results", jr}, {"aggregate", ja}};
    {
        std::ofstream out(o.out / "tradeoff.json");
        out << root.dump(1) << "\n";
        if (!out) throw Error((o.out / "tradeoff.json").string(), "cannot write");
    }

    // ---- tradeoff.png ----------------------------------------------------------------------
    std::vector<tradeoff::PlotPoint> pts;
    for (const Agg& a : agg) pts.push_back({a.ms, a.psnr, int(a.familyIndex), a.pareto});
    const tradeoff::PlotImage plot = tradeoff::drawScatter(pts);
    reference::writeImage8(o.out / "tradeoff.png", plot.rgb, plot.width, plot.height, 3);

    // ---- tradeoff.md -----------------------------------------------------------------------
    std::ostringstream md;
    md << "# AO speed and accuracy\n\n";
    md << "Produced by `" << o.command << "` in " << fmt(seconds / 60.0, 1) << " minutes on " << cpuModel() << " ("
       << std::thread::hardware_concurrency() << " hardware threads), " << renderer << ", " << o.width << "x"
       << o.height << ". Reference: ray-traced AO of the same eye-space triangles, pixels and geometric normals as the GPU frame "
       << "(cosine-weighted rays of length = AO radius, " << o.minRays << " to " << o.maxRays << " rays a pixel, target "
       << "standard error " << o.targetError << "). GPU time: median over " << o.frames << " frames (after " << o.warmup
       << " warm-up frames) of the sum of the timer queries of every pass (G-buffer, AO, blur, composite); `AO ms` leaves out "
       << "the G-buffer and composite. Radii: " ;
    for (std::size_t i = 0; i < fractions.size(); ++i) md << (i ? ", " : "") << "r" << i << " = " << fractions[i];
    md << " of each scene's bounding-box diagonal. Metrics as engine/reference/Metrics.h (PSNR sRGB: of sRGB-encoded visibility, "
       << "XeGTAO's protocol; bias > 0 over-occludes).\n\n";
    md << "## Fit of each method's free parameters\n\n";
    md << "Fitted once, on " << fitScene << " view " << fitView << " at radius r" << midRadius << ", without blur, fp16, full "
       << "resolution, by exhaustive grid search maximising PSNR sRGB; then held fixed for every other setting, view and scene.\n\n";
    md << "| method | samples | searched | fitted | PSNR sRGB at fit |\n|---|---|---|---|---|\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Family& f = fams[fi];
        auto grid = [](const std::vector<float>& g) {
            std::string s = "{";
            for (std::size_t i = 0; i < g.size(); ++i) {
                char buf[32];
                std::snprintf(buf, sizeof buf, "%g", double(g[i]));
                s += (i ? ", " : "") + std::string(buf);
            }
            return s + "}";
        };
        std::string searched = "strength " + grid(f.strengthGrid), got = "strength " + fmt(fitted[fi].settings.strength, 4);
        for (std::size_t p = 0; p < f.fitted.size(); ++p) {
            const std::string key(f.fitted[p]->key);
            searched += " x " + key + " " + grid(f.grids[p]);
            got += ", " + key + " " + fmt(fitted[fi].settings.parameter(key), 4);
        }
        md << "| " << f.key << " | " << f.samples[f.samples.size() / 2] << " | " << searched << " | " << got << " | "
           << fmt(fitted[fi].psnr) << " |\n";
    }
    md << "\n## Per method: best setting (mean over all views)\n\n";
    md << "Colours in tradeoff.png: ";
    static const char* kColourNames[] = {"blue", "orange", "green", "red", "purple", "brown", "pink", "grey"};
    for (std::size_t fi = 0; fi < fams.size(); ++fi) md << (fi ? ", " : "") << fams[fi].key << " " << kColourNames[fi % 8];
    md << "; x = mean GPU ms a frame (log scale), y = mean PSNR sRGB (dB); the black line and rings mark the Pareto front.\n\n";
    md << "| method | best setting | views | ms | PSNR sRGB | PSNR linear | MAE | RMSE | bias | SSIM |\n|---|---|---|---|---|---|---|---|---|---|\n";
    for (std::size_t fi = 0; fi < fams.size(); ++fi) {
        const Agg* best = nullptr;
        for (const Agg& a : agg)
            if (a.familyIndex == fi && (!best || a.psnr > best->psnr)) best = &a;
        if (!best) continue;
        md << "| " << best->family << " | " << best->settings << " | " << best->n << " | " << fmt(best->ms) << " | " << fmt(best->psnr)
           << " | " << fmt(best->psnrLin) << " | " << fmt(best->mae, 4) << " | " << fmt(best->rmse, 4) << " | " << fmt(best->bias, 4)
           << " | " << fmt(best->ssim, 3) << " |\n";
    }
    md << "\n## Pareto set (mean over all views; faster and at least as accurate as nothing else)\n\n";
    md << "| method | setting | ms | AO ms | PSNR sRGB | PSNR linear | SSIM |\n|---|---|---|---|---|---|---|\n";
    {
        std::vector<const Agg*> front;
        for (const Agg& a : agg)
            if (a.pareto) front.push_back(&a);
        std::sort(front.begin(), front.end(), [](const Agg* a, const Agg* b) { return a->ms < b->ms; });
        for (const Agg* a : front)
            md << "| " << a->family << " | " << a->settings << " | " << fmt(a->ms) << " | " << fmt(a->aoMs) << " | " << fmt(a->psnr)
               << " | " << fmt(a->psnrLin) << " | " << fmt(a->ssim, 3) << " |\n";
    }
    md << "\n## Every measurement\n\n";
    md << "| scene | view | method | settings | ms | AO ms | PSNR sRGB | PSNR linear | MAE | RMSE | bias | SSIM |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const Result& r : results)
        md << "| " << r.scene << " | " << r.view << " | " << r.family << " | " << r.settings << " (radius " << fmt(r.radius, 3) << ") | "
           << fmt(r.ms) << " | " << fmt(r.aoMs) << " | " << fmt(r.m.psnrSrgbVisibility) << " | " << fmt(r.m.psnrLinear) << " | "
           << fmt(r.m.mae, 4) << " | " << fmt(r.m.rmse, 4) << " | " << fmt(r.m.bias, 4) << " | " << fmt(r.m.ssim, 3) << " |\n";
    {
        std::ofstream out(o.out / "tradeoff.md");
        out << md.str();
        if (!out) throw Error((o.out / "tradeoff.md").string(), "cannot write");
    }
    progress("wrote " + (o.out / "tradeoff.md").string() + ", tradeoff.json, tradeoff.png, heatmaps/ in " + fmt(seconds, 0) + " s");
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (auto exit = parse(argc, argv, options)) return *exit;
    try {
        return runAll(options);
    } catch (const UsageError& e) {
        std::cerr << "rtgi-tradeoff: " << e.what() << " (see rtgi-tradeoff --help)\n";
        return cli::kUsageExit;
    } catch (const std::exception& e) {
        std::cerr << "rtgi-tradeoff: " << e.what() << "\n";
        return 1;
    }
}
