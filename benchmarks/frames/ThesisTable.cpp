// rtgi-bench --thesis-table: the thesis's Figure 11 (fps of SSAO with 8, 16, 32 samples
// and 32 blurred, on Park, Sponza and Sibenik) measured here beside the 2008 numbers, the
// per-pass GPU costs, the AO pass against its fetch-bound limit, and how costs scale with
// triangles, pixels and samples (fitted exponents), all in one run.
//
//     rtgi-bench --thesis-table [--frames N] [--size WxH] [--no-scaling] [--no-extra]
//                [--write docs/benchmarks.md] [--save FILE.json] [--before FILE.json]
//
// Figure 11 is measured twice: at the thesis's AO radius (15 units on the Sibenik 3DS, the
// same fraction of the diagonal elsewhere; the headline and the targets) and at our default,
// 3 % of the diagonal. --write replaces only the part of the file between the two
// rtgi-bench marker comments, so notes written around it survive a re-run. --save keeps
// the per-pass numbers (PassRecord.h); --before puts an earlier run's beside this one's.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <ctime>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "BenchExtensions.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "core/Numbers.h"
#include "MachineLoad.h"
#include "ProgramOptions.h"
#include "frames/Figure11.h"
#include "frames/FrameRig.h"
#include "frames/ProcessStats.h"
#include "frames/PassRecord.h"
#include "frames/PassTable.h"
#include "scene/SceneFraming.h"

namespace rtgi::bench {
namespace {

constexpr const char* kBegin = "<!-- rtgi-bench --thesis-table: begin (generated; edit outside these markers) -->";
constexpr const char* kEnd = "<!-- rtgi-bench --thesis-table: end -->";

std::string fmt(const char* f, double a) { return formatNumber(f, a); }
std::string thousands(std::size_t n) {
    std::string s = std::to_string(n);
    for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
    return s;
}

struct Options {
    int frames = kPathFrames;
    std::uint32_t w = 512, h = 512;
    bool scaling = true, extra = true, allowLoad = false;
    std::string write, save, before;
};

// std::nullopt when the table should be made, else the exit code (0 after --help, 2 after
// a bad command line, its message printed).
std::optional<int> parse(int argc, char** argv, Options& o) {
    CLI::App app{"The thesis's Figure 11 and the per-pass costs, scaling fits and targets beside it.",
                 "rtgi-bench --thesis-table"};
    cli::setUp(app);
    bool table = false;
    app.add_flag("--thesis-table", table, "make this report (instead of Google Benchmark's cases)")->required();
    app.add_option("--frames", o.frames, "timed frames per cell, spread over the camera path")
        ->check(cli::atLeast(1))
        ->type_name("N");
    cli::addSizeOption(app, "--size", o.w, o.h, "frame size (default 512x512)");
    app.add_flag_function("--no-scaling", [&](std::int64_t) { o.scaling = false; }, "leave out the scaling with triangles, pixels and samples");
    app.add_flag_function("--no-extra", [&](std::int64_t) { o.extra = false; },
                          "leave out the HAAO and 1280x720 tables");
    app.add_option("--write", o.write, "also put the report into FILE, between its rtgi-bench markers")
        ->type_name("FILE");
    app.add_flag("--allow-load", o.allowLoad, std::string("--write: ") + cli::kAllowLoadHelp);
    app.add_option("--save", o.save, "also write the per-pass medians and quartiles to FILE (JSON), for a later --before")
        ->type_name("FILE.json");
    app.add_option("--before", o.before,
                   "print each per-pass cell of an earlier --save beside this run's, with the ratio; its frame size and "
                   "cells must be this run's")
        ->type_name("FILE.json");
    return cli::parse(app, argc, argv);
}

std::string verdict(bool ok) { return ok ? "**met**" : "**missed**"; }

// An absolute path as its file name: the report is committed, so no machine's folders go in it.
std::string fileName(const std::string& arg) {
    return !arg.empty() && arg[0] == '/' ? std::filesystem::path(arg).filename().string() : arg;
}

// The two AO radii the Figure 11 table is measured at: the thesis's (thesisRadiusFraction,
// FrameRig.h) and ours, 3 % of the diagonal (SceneFraming's default).
struct RadiusTable {
    const char* id;        // the key in --save files
    const char* heading;   // in the report
};
constexpr RadiusTable kRadii[] = {{"thesis-radius", "the thesis's AO radius"},
                                  {"diagonal-3", "an AO radius of 3 % of the diagonal"}};
constexpr int kTables = int(std::size(kRadii));

// The every-method table: a frame of the ray-marching methods takes seconds on llvmpipe at
// 1280x720, so a cell gets as many of --frames as fit in kCellBudgetMs (at least
// kMinCellFrames, after one warm-up frame), judged by a two-frame probe; every other cell gets
// them all. The frame count is in the cell.
constexpr double kCellBudgetMs = 8000;
constexpr int kMinCellFrames = 3;

int cellFrames(FrameRig& rig, BenchScene& scene, const ao::AOSettings& s, std::uint32_t w, std::uint32_t h, float radius,
               int frames) {
    if (frames <= kMinCellFrames) return frames;
    const FrameStats probe = rig.run(scene, s, w, h, {.warmup = 1, .frames = 2, .staticFrame = true, .radius = radius});
    const int fit = int(kCellBudgetMs / std::max(probe.medianMs, 1e-3));
    return std::clamp(fit, kMinCellFrames, frames);
}

int runTable(int argc, char** argv) {
    Options o;
    if (auto exit = parse(argc, argv, o)) return *exit;
    // --write makes the committed report: refused on a busy machine before any work.
    if (!o.write.empty())
        if (auto why = cli::busyMachine(o.allowLoad)) {
            std::fprintf(stderr, "rtgi-bench --thesis-table --write: %s\n", why->c_str());
            return 1;
        }
    // An unreadable --before file is refused before any frame is drawn.
    std::optional<PassRecord> before;
    if (!o.before.empty()) {
        try {
            before = loadPassRecord(o.before);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rtgi-bench --thesis-table: --before %s\n", e.what());
            return 1;
        }
    }
    FrameRig* rig = nullptr;
    try {
        rig = &FrameRig::get();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rtgi-bench --thesis-table: no GL device: %s\n", e.what());
        return 1;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::string loadStart = loadAverage();
    // Fewer frames than a path loop: spread them over the whole loop (fixed step, strided).
    const int stride = std::max(1, kPathFrames / o.frames);
    std::ostringstream md;
    auto progress = [](const std::string& what) { std::fprintf(stderr, "[thesis-table] %s\n", what.c_str()); };
    const std::string size = std::to_string(o.w) + "×" + std::to_string(o.h);

    // ---- The scenes and their radii ---------------------------------------------------
    BenchScene* scenes[3] = {};
    std::string absent[3];
    for (int r = 0; r < 3; ++r)
        if (!(scenes[r] = rig->scene(kThesis[r].key))) absent[r] = rig->whyAbsent(kThesis[r].key);
    const float thesisFraction = thesisRadiusFraction(scenes[2]);
    auto radius = [&](int t, int r) {
        return t == 0 ? thesisFraction * scenes[r]->diagonal : kAORadiusOfDiagonal * scenes[r]->diagonal;
    };

    // This run's cells, known before it starts: a --before file of other cells is refused now.
    PassRecord now{.size = std::to_string(o.w) + "x" + std::to_string(o.h), .renderer = rig->renderer(), .cells = {}};
    for (int t = 0; t < kTables; ++t)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; scenes[r] && c < 4; ++c) now.cells.push_back({kRadii[t].id, kThesis[r].name, kColumns[c], {}, {}, {}});
    if (before) {
        try {
            requireSameCells(o.before, *before, now);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rtgi-bench --thesis-table: --before %s\n", e.what());
            return 1;
        }
    }

    // ---- Figure 11 at both radii -------------------------------------------------------
    struct Cell { bool have = false; FrameStats st; };
    Cell cells[kTables][3][4];
    now.cells.clear();
    for (int t = 0; t < kTables; ++t)
        for (int r = 0; r < 3; ++r) {
            if (!scenes[r]) continue;
            for (int c = 0; c < 4; ++c) {
                progress(scenes[r]->name + " " + kColumns[c] + ", " + kRadii[t].heading);
                RunOptions run{.warmup = 5, .frames = o.frames, .fetchBound = true, .stride = stride, .radius = radius(t, r)};
                cells[t][r][c] = {true, rig->run(*scenes[r], figure11Column(c), o.w, o.h, run)};
                now.cells.push_back(toCell(kRadii[t].id, kThesis[r].name, kColumns[c], cells[t][r][c].st));
            }
        }
    if (!o.save.empty()) {
        try {
            savePassRecord(o.save, now);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rtgi-bench --thesis-table: --save %s\n", e.what());
            return 1;
        }
        std::fprintf(stderr, "[thesis-table] saved the per-pass numbers to %s\n", o.save.c_str());
    }

    md << "### AO radius\n\n"
       << "The thesis: \"Our sphere has radius 15\", on the Sibenik 3DS it measured; our loader keeps that file's units "
          "(the scene is turned Z-up to Y-up, not scaled), so 15 units there: "
       << fmt("%.2f %%", 100.0 * thesisFraction) << " of its bounding box's diagonal"
       << (scenes[2] ? "" : " (Sibenik absent from this run: the fraction measured on it once)")
       << ". The headline table uses that fraction of every scene's diagonal; the second table uses our default, 3 %.\n\n"
       << "| scene | diagonal | thesis radius | 3 % radius |\n| --- | --- | --- | --- |\n";
    for (int r = 0; r < 3; ++r)
        if (scenes[r])
            md << "| " << kThesis[r].name << " | " << fmt("%.1f", scenes[r]->diagonal) << " | " << fmt("%.2f", radius(0, r))
               << " | " << fmt("%.2f", radius(1, r)) << " |\n";
    md << "\n";

    double worstRatio[kTables][3];
    for (int t = 0; t < kTables; ++t) {
        md << "### Figure 11, reproduced" << (t == 0 ? "" : " again") << " at " << kRadii[t].heading << " (" << size
           << ", SSAO, median of " << o.frames << " frames spread along the camera path)\n\n"
           << "Each cell: **our fps** (our median frame ms) — thesis fps (GeForce 8800GT, 2008) — our / thesis.\n\n"
           << "| scene (our triangles; thesis polygons) | 8 samples | 16 | 32 | blurred 32 |\n| --- | --- | --- | --- | --- |\n";
        for (int r = 0; r < 3; ++r) {
            worstRatio[t][r] = 1e9;
            md << "| " << kThesis[r].name << " (" << (scenes[r] ? thousands(scenes[r]->triangles) : "—") << "; "
               << thousands(std::size_t(kThesis[r].polygons)) << ") |";
            for (int c = 0; c < 4; ++c) {
                if (!cells[t][r][c].have) { md << " n/a — thesis " << kThesis[r].fps[c] << " |"; continue; }
                const double ms = cells[t][r][c].st.medianMs, fps = 1000.0 / std::max(ms, 1e-9);
                const double ratio = fps / kThesis[r].fps[c];
                worstRatio[t][r] = std::min(worstRatio[t][r], ratio);
                md << " **" << fmt("%.0f", fps) << "** (" << fmt("%.1f ms", ms) << ") — " << kThesis[r].fps[c] << " — "
                   << fmt("%.1fx", ratio) << " |";
            }
            md << "\n";
        }
        md << "\n";
        if (t > 0) continue;
        for (int r = 0; r < 3; ++r)
            if (!absent[r].empty()) md << "- " << kThesis[r].name << ": not measured, " << absent[r] << "\n";
        for (int r = 0; r < 3; ++r)
            if (scenes[r])
                md << "- " << kThesis[r].name << ": " << scenes[r]->source
                   << "; least surface coverage along the path (every 24th frame): "
                   << fmt("%.0f %%", 100.0 * cells[0][r][0].st.coverage) << "\n";
        md << "\n";
    }

    // ---- Per-pass costs and the fetch-bound limit, both radii ---------------------------
    for (int t = 0; t < kTables; ++t) {
        md << "### Per-pass GPU time at " << kRadii[t].heading << " (ms, median (25th–75th percentile) of "
           << o.frames << " frames, timer queries), " << size << "\n\n";
        if (t == 0)
            md << "`fetch` is the SSAO pass's texel-fetch floor, shaders/fetchbound.frag, run in the same frame right after "
                  "the SSAO pass and timed by its own query: it sets up each pixel and places and skips every sample by the "
                  "same code as ssao.frag (shaders/include/ssaosamples.glsl), so it fetches the same texels, and leaves out "
                  "SSAO's occlusion math. It is a floor for this rasterizer's texel fetches and their addressing, not a "
                  "memory-bandwidth limit. `ssao / fetch` is how far that math lifts the pass above it. `GPU sum` adds the "
                  "pass medians; `frame` is wall clock around render() + finish(), less the fetch floor's own time."
               << (before ? " `← was B, R`: the same cell in " + fileName(o.before) + " (renderer: " + before->renderer +
                                "), R = now / before (below 1: faster now)."
                          : std::string())
               << "\n\n";
        md << passTable(now, kRadii[t].id, before ? &*before : nullptr) << "\n";
    }

    // ---- Anisotropic filtering: the scene manager's 4x against ours (off) ---------------
    if (BenchScene* s = scenes[1]) {
        progress("Sponza SSAO 8 with 4x anisotropic material filtering");
        s->manager->setMaterialAnisotropy(4);
        const FrameStats a4 =
            rig->run(*s, figure11Column(0), o.w, o.h, {.warmup = 5, .frames = o.frames, .stride = stride, .radius = radius(0, 1)});
        s->manager->setMaterialAnisotropy(1);
        const FrameStats& a1 = cells[0][1][0].st;
        md << "Material textures are sampled trilinear without anisotropic filtering here. With 4x anisotropic "
              "filtering, Sponza SSAO 8 at " << size << " (thesis radius) costs "
           << fmt("%.1f ms", a4.medianMs) << " a frame (G-buffer " << fmt("%.1f ms", a4.pass("gbuffer")) << ") against "
           << fmt("%.1f ms", a1.medianMs) << " (G-buffer " << fmt("%.1f ms", a1.pass("gbuffer")) << ").\n\n";
    }

    // ---- HAAO and 1280x720 --------------------------------------------------------------
    if (o.extra) {
        struct M { std::string name; ao::AOSettings s; };
        // The thesis's four SSAO columns, then every other technique at 16 samples (the registry's order).
        std::vector<M> ms = {{"SSAO 8", figure11Column(0)}, {"SSAO 16", figure11Column(1)}, {"SSAO 32", figure11Column(2)}, {"SSAO 32 blurred", figure11Column(3)}};
        for (const ao::TechniqueInfo& t : ao::techniques())
            if (t.method != ao::AOMethod::SSAO) ms.push_back({std::string(t.label), {.method = t.method, .samples = 16}});
        const std::pair<std::uint32_t, std::uint32_t> sizes[] = {{o.w, o.h}, {1280, 720}};
        md << "### Every method at " << size << " and 1280×720 (thesis radius; fps, median frame ms; HAAO gathers "
           << "16 pixels; AO pass GPU ms in brackets, and for RTAO the CPU ms of its BVH's top level, refits and uploads; a cell "
           << "whose frames take seconds here gets as many of the " << o.frames << " frames as fit in "
           << fmt("%.0f", kCellBudgetMs / 1000.0) << " s, at least " << kMinCellFrames << " after one warm-up frame, and says how many)\n\n| scene | size |";
        for (const auto& m : ms) md << " " << m.name << " |";
        md << "\n| --- | --- |";
        for (std::size_t i = 0; i < std::size(ms); ++i) md << " --- |";
        md << "\n";
        for (int r = 0; r < 3; ++r) {
            BenchScene* s = scenes[r];
            if (!s) continue;
            for (const auto& [w, h] : sizes) {
                md << "| " << kThesis[r].name << " | " << w << "×" << h << " |";
                for (std::size_t i = 0; i < std::size(ms); ++i) {
                    FrameStats st;
                    int frames = o.frames;
                    if (w == o.w && h == o.h && i < 4) st = cells[0][r][i].st;
                    else {
                        frames = cellFrames(*rig, *s, ms[i].s, w, h, radius(0, r), o.frames);
                        progress(s->name + " " + ms[i].name + " " + std::to_string(w) + "x" + std::to_string(h) + ", " +
                                 std::to_string(frames) + " frames");
                        const int cellStride = std::max(1, kPathFrames / frames);
                        st = rig->run(*s, ms[i].s, w, h,
                                      {.warmup = frames < o.frames ? 1 : 5, .frames = frames, .stride = cellStride, .radius = radius(0, r)});
                    }
                    double aoMs = 0;   // the technique's own passes
                    for (const auto& [pass, passMs] : st.passMs)
                        if (ao::isTechniquePass(pass)) aoMs += passMs;
                    // A method that traces the scene: its BVH's CPU work a frame beside the GPU passes.
                    const std::string bvh = st.bvhCpuSpread.median > 0 ? fmt(" + BVH CPU %.2f", st.bvhCpuSpread.median) : "";
                    md << " " << fmt("%.0f", 1000.0 / std::max(st.medianMs, 1e-9)) << " / " << fmt("%.1f ms", st.medianMs)
                       << " [" << fmt("%.1f", aoMs) << bvh << "]" << (frames < o.frames ? " (" + std::to_string(frames) + " frames)" : "")
                       << " |";
                }
                md << "\n";
            }
        }
        md << "\n";
    }

    // ---- Scaling ------------------------------------------------------------------------
    struct Fit { double exponent = 0; bool ok = false; };
    Fit triAO, triGB, triGBWall, pixAO, smpAO, smpFetch, pixFetch;
    if (o.scaling) {
        const RunOptions fixed{.warmup = 3, .frames = std::min(o.frames, 30), .fetchBound = false, .staticFrame = true};
        const ao::AOSettings s16{.method = ao::AOMethod::SSAO, .samples = 16};
        // (b, c) triangles: one view, tessellation raised.
        md << "### Scaling with triangles (same view: 16 spheres on a plane, tessellation raised; SSAO 16, 512×512)\n\n"
           << "`G-buffer wall` = frame wall time with AO off minus the composite pass, a check on the timer query "
              "(on llvmpipe vertex shading and binning run on the calling thread; the two agree when the query "
              "covers them).\n\n"
           << "| triangles | ssao ms | gbuffer GPU ms | G-buffer wall ms | frame (AO off) ms |\n| --- | --- | --- | --- | --- |\n";
        std::vector<double> tx, ay, gy, gwy;
        for (int seg : {10, 20, 40, 80, 138}) {
            BenchScene* s = rig->scene("tess:" + std::to_string(seg));
            if (!s) continue;
            progress("scaling: " + std::to_string(s->triangles) + " triangles");
            const FrameStats a = rig->run(*s, s16, 512, 512, fixed);
            const FrameStats n = rig->run(*s, {.method = ao::AOMethod::None}, 512, 512, fixed);
            const double gw = std::max(1e-3, n.medianMs - n.pass("composite"));
            tx.push_back(double(s->triangles));
            ay.push_back(a.pass("ssao"));
            gy.push_back(n.pass("gbuffer"));
            gwy.push_back(gw);
            md << "| " << thousands(s->triangles) << " | " << fmt("%.2f", a.pass("ssao")) << " | "
               << fmt("%.2f", n.pass("gbuffer")) << " | " << fmt("%.2f", gw) << " | " << fmt("%.2f", n.medianMs) << " |\n";
        }
        triAO = {logLogSlope(tx, ay), tx.size() >= 2};
        triGB = {logLogSlope(tx, gy), tx.size() >= 2};
        triGBWall = {logLogSlope(tx, gwy), tx.size() >= 2};
        md << "\n";

        // (b) pixels and samples: a real view (Sponza, else Park), frame 0 held still.
        const int row = scenes[1] ? 1 : 0;
        BenchScene* s = scenes[row];
        md << "### Scaling with pixels and samples (" << s->name << ", frame 0 held still, thesis radius "
           << fmt("%.2f", radius(0, row)) << ")\n\n"
           << "| size | samples | ssao ms | fetch ms | ssao / fetch | frame ms |\n| --- | --- | --- | --- | --- | --- |\n";
        std::vector<double> px, py, pf, sx, sy, sf;
        RunOptions fb = fixed;
        fb.fetchBound = true;
        fb.radius = radius(0, row);
        for (std::uint32_t d : {256u, 512u, 1024u}) {
            progress("scaling: " + std::to_string(d) + "^2");
            const FrameStats st = rig->run(*s, s16, d, d, fb);
            px.push_back(double(d) * d);
            py.push_back(st.pass("ssao"));
            pf.push_back(st.fetchBoundMs);
            md << "| " << d << "×" << d << " | 16 | " << fmt("%.2f", st.pass("ssao")) << " | " << fmt("%.2f", st.fetchBoundMs)
               << " | " << fmt("%.2f", st.pass("ssao") / std::max(st.fetchBoundMs, 1e-9)) << " | "
               << fmt("%.2f", st.medianMs) << " |\n";
        }
        for (int n : {8, 16, 32, 64}) {
            progress("scaling: " + std::to_string(n) + " samples");
            const FrameStats st = rig->run(*s, {.method = ao::AOMethod::SSAO, .samples = n}, 512, 512, fb);
            sx.push_back(n);
            sy.push_back(st.pass("ssao"));
            sf.push_back(st.fetchBoundMs);
            md << "| 512×512 | " << n << " | " << fmt("%.2f", st.pass("ssao")) << " | " << fmt("%.2f", st.fetchBoundMs)
               << " | " << fmt("%.2f", st.pass("ssao") / std::max(st.fetchBoundMs, 1e-9)) << " | "
               << fmt("%.2f", st.medianMs) << " |\n";
        }
        pixAO = {logLogSlope(px, py), true};
        pixFetch = {logLogSlope(px, pf), true};
        smpAO = {logLogSlope(sx, sy), true};
        smpFetch = {logLogSlope(sx, sf), true};
        md << "\n### Fitted exponents (least squares on log-log: cost ∝ x^k)\n\n"
           << "| cost | against | k | target |\n| --- | --- | --- | --- |\n"
           << "| SSAO pass | triangles | " << fmt("%.3f", triAO.exponent) << " | < 0.1: " << verdict(triAO.exponent < 0.1) << " |\n"
           << "| SSAO pass | pixels | " << fmt("%.3f", pixAO.exponent) << " | 0.9–1.1: "
           << verdict(pixAO.exponent >= 0.9 && pixAO.exponent <= 1.1) << " |\n"
           << "| SSAO pass | samples | " << fmt("%.3f", smpAO.exponent) << " | 0.9–1.1: "
           << verdict(smpAO.exponent >= 0.9 && smpAO.exponent <= 1.1) << " |\n"
           << "| fetch-bound pass | pixels | " << fmt("%.3f", pixFetch.exponent) << " | (reference) |\n"
           << "| fetch-bound pass | samples | " << fmt("%.3f", smpFetch.exponent) << " | (reference) |\n"
           << "| G-buffer, GPU timer | triangles | " << fmt("%.3f", triGB.exponent) << " | (measured) |\n"
           << "| G-buffer, wall clock | triangles | " << fmt("%.3f", triGBWall.exponent) << " | (measured) |\n\n";
    }

    // ---- Targets (issue 15), from the thesis-radius cells ------------------------------
    md << "### Targets (issue 15; the thesis-radius table at " << size << ")\n\n";
    for (int r = 1; r < 3; ++r) {
        if (!scenes[r]) { md << "- " << kThesis[r].name << ": not measured (scene data absent)\n"; continue; }
        md << "- " << kThesis[r].name << ", every Figure 11 cell ≥ 1.5x the thesis's fps: " << verdict(worstRatio[0][r] >= 1.5)
           << " (worst cell " << fmt("%.2fx", worstRatio[0][r]) << "; aim 3x: " << (worstRatio[0][r] >= 3.0 ? "met" : "not met")
           << ")\n";
    }
    struct Worst { double value = 0; std::string where; };
    Worst gbuffer, composite, fetch;
    for (const PassCell& c : now.cells) {
        if (c.table != kRadii[0].id) continue;
        const std::string where = c.scene + ", " + c.config;
        auto worse = [&](Worst& w, double v) { if (v > w.value) w = {v, where}; };
        if (c.scene == kThesis[1].name) worse(gbuffer, passMedian(c, "gbuffer"));
        worse(composite, passMedian(c, "composite"));
        const Quartiles* ssao = c.pass("ssao");
        worse(fetch, ssao && c.fetch.median > 0 ? ssao->median / c.fetch.median : 1e9);
    }
    auto worst = [&](const Worst& w, const char* unit) { return " (worst " + fmt(unit, w.value) + ", " + w.where + ")"; };
    if (scenes[1])
        md << "- Sponza G-buffer ≤ 5 ms in every cell: " << verdict(gbuffer.value <= 5.0) << worst(gbuffer, "%.2f ms") << "\n";
    if (!now.cells.empty())
        md << "- Composite ≤ 2 ms in every cell: " << verdict(composite.value <= 2.0) << worst(composite, "%.2f ms") << "\n"
           << "- SSAO pass ≤ 1.5x its fetch floor in every cell: " << verdict(fetch.value <= 1.5) << worst(fetch, "%.2fx")
           << "\n";
    if (o.scaling)
        md << "- SSAO cost against samples, exponent 0.9–1.1: " << verdict(smpAO.exponent >= 0.9 && smpAO.exponent <= 1.1)
           << " (k = " << fmt("%.3f", smpAO.exponent) << ")\n";
    md << "\n";

    // ---- Machine -------------------------------------------------------------------------
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char date[64];
    const std::time_t clock = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&clock));
    std::string cmd = "rtgi-bench";
    for (int i = 1; i < argc; ++i) cmd += " " + fileName(argv[i]);
    std::ostringstream head;
    head << "### Machine and run\n\n"
         << "- CPU: " << cpuModel() << ", " << std::thread::hardware_concurrency() << " logical cores\n"
         << "- Renderer: " << rig->renderer() << " — OpenGL " << rig->rendererVersion() << " (EGL, headless)\n"
         << "- Load average (1/5/15 min) at start: " << loadStart << "; at end: " << loadAverage() << "\n"
         << "- Run: `" << cmd << "`, " << date << ", " << fmt("%.0f s", secs) << "; warm-up 5 frames, then "
         << o.frames << " frames, every " << stride << (stride == 1 ? "st" : "th") << " frame of the camera path (scene time 1/60 s a frame, path " << kPathFrames << " frames a loop, one "
         << "animated node, one moving light); each frame ends with finish()\n\n";
    const std::string body = head.str() + md.str();
    std::fputs(body.c_str(), stdout);

    if (!o.write.empty()) {
        std::string above, below;
        {
            std::ifstream in(o.write);
            if (in) {
                std::stringstream ss;
                ss << in.rdbuf();
                const std::string old = ss.str();
                const auto b = old.find(kBegin), e = old.find(kEnd);
                if (b != std::string::npos && e != std::string::npos && e > b) {
                    above = old.substr(0, b);
                    below = old.substr(e + std::strlen(kEnd));
                } else {
                    above = old + "\n";
                }
            } else {
                above = "# Benchmarks\n\nGenerated by `rtgi-bench --thesis-table --write docs/benchmarks.md`.\n\n";
            }
        }
        std::ofstream out(o.write, std::ios::trunc);
        out << above << kBegin << "\n" << body << kEnd << below;
        if (below.empty()) out << "\n";
        if (!out) {
            std::fprintf(stderr, "rtgi-bench --thesis-table: cannot write %s\n", o.write.c_str());
            return 1;
        }
        std::fprintf(stderr, "[thesis-table] wrote %s\n", o.write.c_str());
    }
    // The run doubles as a smoke test (tests/bench): any validation error fails it.
    if (const std::size_t errors = rig->device().validation().count()) {
        std::fprintf(stderr, "rtgi-bench --thesis-table: %zu validation errors (first: %s)\n", errors,
                     std::string(render::id(rig->device().validation().errors().front())).c_str());
        return 1;
    }
    return 0;
}

const bool registered = addCustomMode({"--thesis-table", runTable});

} // namespace
} // namespace rtgi::bench
