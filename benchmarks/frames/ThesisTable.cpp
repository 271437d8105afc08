// rtgi-bench --thesis-table: the thesis's Figure 11 (fps of SSAO with 8, 16, 32 samples
// and 32 blurred, on Park, Sponza and Sibenik) measured here beside the 2008 numbers, the
// per-pass GPU costs, the AO pass against its fetch-bound limit, and how costs scale with
// triangles, pixels and samples (fitted exponents), all in one run.
//
//     rtgi-bench --thesis-table [--frames N] [--size WxH] [--no-scaling] [--no-extra]
//                [--write docs/benchmarks.md]
//
// --write replaces only the part of the file between the two rtgi-bench marker comments,
// so notes written around it survive a re-run.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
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
#include "ProgramOptions.h"
#include "frames/FrameRig.h"

namespace rtgi::bench {
namespace {

constexpr const char* kBegin = "<!-- rtgi-bench --thesis-table: begin (generated; edit outside these markers) -->";
constexpr const char* kEnd = "<!-- rtgi-bench --thesis-table: end -->";

struct ThesisRow {
    const char* key;
    const char* name;
    int polygons;
    int fps[4];
};
// Figure 11 of the thesis (facts.md): AMD Athlon64 X2 4400+, GeForce 8800GT 512 MB, 2008.
constexpr ThesisRow kThesis[] = {{"park", "Park", 29174, {39, 38, 25, 20}},
                                 {"sponza", "Sponza Atrium", 66454, {38, 38, 21, 18}},
                                 {"sibenik", "Sibenik", 80479, {38, 31, 24, 17}}};
const char* const kColumns[] = {"8 samples", "16", "32", "blurred 32"};

ao::AOSettings column(int c) {
    return {.method = ao::AOMethod::SSAO, .samples = c == 0 ? 8 : c == 1 ? 16 : 32, .blur = c == 3};
}

std::string fmt(const char* f, double a) { return formatNumber(f, a); }
std::string thousands(std::size_t n) {
    std::string s = std::to_string(n);
    for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
    return s;
}

std::string loadAvg() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    in >> a >> b >> c;
    return a + " " + b + " " + c;
}

struct Options {
    int frames = kPathFrames;
    std::uint32_t w = 512, h = 512;
    bool scaling = true, extra = true;
    std::string write;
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
    app.add_option_function<std::string>(
           "--size",
           [&](const std::string& s) {
               const auto size = cli::toSize(s);
               o.w = size.width, o.h = size.height;
           },
           "frame size (default 512x512)")
        ->check(cli::sizeWxH(1, 16384))
        ->type_name("WxH");
    app.add_flag_function("--no-scaling", [&](std::int64_t) { o.scaling = false; }, "leave out the scaling with triangles, pixels and samples");
    app.add_flag_function("--no-extra", [&](std::int64_t) { o.extra = false; },
                          "leave out the HAAO and 1280x720 tables");
    app.add_option("--write", o.write, "also put the report into FILE, between its rtgi-bench markers")
        ->type_name("FILE");
    return cli::parse(app, argc, argv);
}

std::string verdict(bool ok) { return ok ? "**met**" : "**missed**"; }

int runTable(int argc, char** argv) {
    Options o;
    if (auto exit = parse(argc, argv, o)) return *exit;
    FrameRig* rig = nullptr;
    try {
        rig = &FrameRig::get();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rtgi-bench --thesis-table: no GL device: %s\n", e.what());
        return 1;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const std::string loadStart = loadAvg();
    // Fewer frames than a path loop: spread them over the whole loop (fixed step, strided).
    const int stride = std::max(1, kPathFrames / o.frames);
    const RunOptions run{.warmup = 5, .frames = o.frames, .fetchBound = true, .stride = stride};
    std::ostringstream md;
    auto progress = [](const std::string& what) { std::fprintf(stderr, "[thesis-table] %s\n", what.c_str()); };

    // ---- Figure 11 -------------------------------------------------------------------
    struct Cell { bool have = false; FrameStats st; };
    Cell cells[3][4];
    std::size_t triangles[3] = {0, 0, 0};
    std::string sources[3], absent[3];
    for (int r = 0; r < 3; ++r) {
        BenchScene* s = rig->scene(kThesis[r].key);
        if (!s) { absent[r] = rig->whyAbsent(kThesis[r].key); continue; }
        triangles[r] = s->triangles;
        sources[r] = s->source;
        for (int c = 0; c < 4; ++c) {
            progress(s->name + " " + kColumns[c]);
            cells[r][c] = {true, rig->run(*s, column(c), o.w, o.h, run)};
        }
    }
    const std::string size = std::to_string(o.w) + "×" + std::to_string(o.h);
    md << "### Figure 11, reproduced (" << size << ", SSAO, median of " << o.frames << " frames spread along the camera path)\n\n"
       << "Each cell: **our fps** (our median frame ms) — thesis fps (GeForce 8800GT, 2008) — our / thesis.\n\n"
       << "| scene (our triangles; thesis polygons) | 8 samples | 16 | 32 | blurred 32 |\n| --- | --- | --- | --- | --- |\n";
    double worstRatio[3] = {1e9, 1e9, 1e9};
    for (int r = 0; r < 3; ++r) {
        md << "| " << kThesis[r].name << " (" << (cells[r][0].have ? thousands(triangles[r]) : "—") << "; "
           << thousands(std::size_t(kThesis[r].polygons)) << ") |";
        for (int c = 0; c < 4; ++c) {
            if (!cells[r][c].have) { md << " n/a — thesis " << kThesis[r].fps[c] << " |"; continue; }
            const double ms = cells[r][c].st.medianMs, fps = 1000.0 / std::max(ms, 1e-9);
            const double ratio = fps / kThesis[r].fps[c];
            worstRatio[r] = std::min(worstRatio[r], ratio);
            md << " **" << fmt("%.0f", fps) << "** (" << fmt("%.1f ms", ms) << ") — " << kThesis[r].fps[c] << " — "
               << fmt("%.1fx", ratio) << " |";
        }
        md << "\n";
    }
    md << "\n";
    for (int r = 0; r < 3; ++r)
        if (!absent[r].empty()) md << "- " << kThesis[r].name << ": not measured, " << absent[r] << "\n";
    for (int r = 0; r < 3; ++r)
        if (cells[r][0].have) md << "- " << kThesis[r].name << ": " << sources[r] << "; least surface coverage along the path (every 24th frame): "
                                 << fmt("%.0f %%", 100.0 * cells[r][0].st.coverage) << "\n";
    md << "\n";

    // ---- Per-pass costs and the fetch-bound limit --------------------------------------
    md << "### Per-pass GPU time (ms, medians, timer queries) and the fetch-bound limit, " << size << "\n\n"
       << "`fetch` is the SSAO pass's texel-fetch floor, shaders/fetchbound.frag, run in the same frame right after "
          "the SSAO pass and timed by its own query: it sets up each pixel and places and skips every sample by the "
          "same code as ssao.frag (shaders/include/ssaosamples.glsl), so it fetches the same texels, and leaves out "
          "SSAO's occlusion math. It is a floor for this rasterizer's texel fetches and their addressing, not a "
          "memory-bandwidth limit. `ssao / fetch` is how far that math lifts the pass above it. `frame` is wall "
          "clock around render() + finish(), less the fetch floor's own time.\n\n"
       << "| scene | config | gbuffer | ssao | blur.h | blur.v | composite | GPU sum | frame | fetch | ssao / fetch |\n"
       << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    double worstFetch = 0;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) {
            if (!cells[r][c].have) continue;
            const FrameStats& st = cells[r][c].st;
            const double ratio = st.fetchBoundMs > 0 ? st.pass("ssao") / st.fetchBoundMs : 0.0;
            worstFetch = std::max(worstFetch, ratio);
            auto p = [&](const char* n) { return st.passMs.count(n) ? fmt("%.2f", st.pass(n)) : std::string("—"); };
            md << "| " << kThesis[r].name << " | " << kColumns[c] << " | " << p("gbuffer") << " | " << p("ssao") << " | "
               << p("blur.h") << " | " << p("blur.v") << " | " << p("composite") << " | " << fmt("%.2f", st.gpuSumMs)
               << " | " << fmt("%.2f", st.medianMs) << " | " << fmt("%.2f", st.fetchBoundMs) << " | "
               << fmt("%.2f", ratio) << " |\n";
        }
    md << "\n";

    // ---- Anisotropic filtering: the scene manager's default (4x) against ours (off) ------
    if (BenchScene* s = rig->scene("sponza"); s && cells[1][0].have) {
        progress("Sponza SSAO 8 with 4x anisotropic material filtering");
        s->manager->setMaterialAnisotropy(4);
        const FrameStats a4 = rig->run(*s, column(0), o.w, o.h, {.warmup = 5, .frames = o.frames, .stride = stride});
        s->manager->setMaterialAnisotropy(1);
        const FrameStats& a1 = cells[1][0].st;
        md << "Material textures are sampled trilinear without anisotropic filtering here. With the scene manager's "
              "default 4x anisotropic filtering, Sponza SSAO 8 at " << size << " costs "
           << fmt("%.1f ms", a4.medianMs) << " a frame (G-buffer " << fmt("%.1f ms", a4.pass("gbuffer")) << ") against "
           << fmt("%.1f ms", a1.medianMs) << " (G-buffer " << fmt("%.1f ms", a1.pass("gbuffer")) << ").\n\n";
    }

    // ---- HAAO and 1280x720 --------------------------------------------------------------
    if (o.extra) {
        struct M { std::string name; ao::AOSettings s; };
        // The thesis's four SSAO columns, then every other technique at 16 samples (the registry's order).
        std::vector<M> ms = {{"SSAO 8", column(0)}, {"SSAO 16", column(1)}, {"SSAO 32", column(2)}, {"SSAO 32 blurred", column(3)}};
        for (const ao::TechniqueInfo& t : ao::techniques())
            if (t.method != ao::AOMethod::SSAO) ms.push_back({std::string(t.label), {.method = t.method, .samples = 16}});
        const std::pair<std::uint32_t, std::uint32_t> sizes[] = {{o.w, o.h}, {1280, 720}};
        md << "### Every method at " << size << " and 1280×720 (fps, median frame ms; HAAO gathers 16 pixels; "
           << "AO pass GPU ms in brackets)\n\n| scene | size |";
        for (const auto& m : ms) md << " " << m.name << " |";
        md << "\n| --- | --- |";
        for (std::size_t i = 0; i < std::size(ms); ++i) md << " --- |";
        md << "\n";
        for (int r = 0; r < 3; ++r) {
            BenchScene* s = rig->scene(kThesis[r].key);
            if (!s) continue;
            for (const auto& [w, h] : sizes) {
                md << "| " << kThesis[r].name << " | " << w << "×" << h << " |";
                for (std::size_t i = 0; i < std::size(ms); ++i) {
                    FrameStats st;
                    if (w == o.w && h == o.h && i < 4) st = cells[r][i].st;
                    else {
                        progress(s->name + " " + ms[i].name + " " + std::to_string(w) + "x" + std::to_string(h));
                        st = rig->run(*s, ms[i].s, w, h, {.warmup = 5, .frames = o.frames, .stride = stride});
                    }
                    double aoMs = 0;   // the technique's own passes
                    for (const auto& [pass, passMs] : st.passMs)
                        if (ao::isTechniquePass(pass)) aoMs += passMs;
                    md << " " << fmt("%.0f", 1000.0 / std::max(st.medianMs, 1e-9)) << " / " << fmt("%.1f ms", st.medianMs)
                       << " [" << fmt("%.1f", aoMs) << "] |";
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
        const char* key = rig->scene("sponza") ? "sponza" : "park";
        BenchScene* s = rig->scene(key);
        md << "### Scaling with pixels and samples (" << s->name << ", frame 0 held still)\n\n"
           << "| size | samples | ssao ms | fetch ms | ssao / fetch | frame ms |\n| --- | --- | --- | --- | --- | --- |\n";
        std::vector<double> px, py, pf, sx, sy, sf;
        RunOptions fb = fixed;
        fb.fetchBound = true;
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

    // ---- Targets ------------------------------------------------------------------------
    md << "### Targets\n\n";
    for (int r = 1; r < 3; ++r) {
        if (!cells[r][0].have) { md << "- " << kThesis[r].name << ": not measured (scene data absent)\n"; continue; }
        md << "- " << kThesis[r].name << " at " << size << ", every cell ≥ the thesis's fps: "
           << verdict(worstRatio[r] >= 1.0) << " (worst cell " << fmt("%.2fx", worstRatio[r]) << "; aim 3x: "
           << (worstRatio[r] >= 3.0 ? "met" : "not met") << ")\n";
    }
    md << "- SSAO pass within 1.5x of its fetch-bound limit in every Figure 11 cell: " << verdict(worstFetch <= 1.5 && worstFetch > 0)
       << " (worst " << fmt("%.2fx", worstFetch) << ")\n\n";

    // ---- Machine -------------------------------------------------------------------------
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    char date[64];
    const std::time_t now = std::time(nullptr);
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    std::string cmd = "rtgi-bench";
    for (int i = 1; i < argc; ++i) cmd += std::string(" ") + argv[i];
    std::ostringstream head;
    head << "### Machine and run\n\n"
         << "- CPU: " << cpuModel() << ", " << std::thread::hardware_concurrency() << " logical cores\n"
         << "- Renderer: " << rig->renderer() << " — OpenGL " << rig->rendererVersion() << " (EGL, headless)\n"
         << "- Load average (1/5/15 min) at start: " << loadStart << "; at end: " << loadAvg() << "\n"
         << "- Run: `" << cmd << "`, " << date << ", " << fmt("%.0f s", secs) << "; warm-up 5 frames, then "
         << o.frames << " frames, every " << stride << (stride == 1 ? "st" : "th") << " frame of the camera path (scene time 1/60 s a frame, path " << kPathFrames << " frames a loop, one "
         << "animated node, one moving light); each frame ends with finish()\n\n";
    const std::string body = head.str() + md.str();
    std::fputs(body.c_str(), stdout);

    if (!o.write.empty()) {
        std::string before, after;
        {
            std::ifstream in(o.write);
            if (in) {
                std::stringstream ss;
                ss << in.rdbuf();
                const std::string old = ss.str();
                const auto b = old.find(kBegin), e = old.find(kEnd);
                if (b != std::string::npos && e != std::string::npos && e > b) {
                    before = old.substr(0, b);
                    after = old.substr(e + std::strlen(kEnd));
                } else {
                    before = old + "\n";
                }
            } else {
                before = "# Benchmarks\n\nGenerated by `rtgi-bench --thesis-table --write docs/benchmarks.md`.\n\n";
            }
        }
        std::ofstream out(o.write, std::ios::trunc);
        out << before << kBegin << "\n" << body << kEnd << after;
        if (after.empty()) out << "\n";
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
