// rtgi-bench --backend-table: the thesis's Figure 11 (SSAO 8, 16, 32 and 32 blurred on Park,
// Sponza and Sibenik, at the thesis's AO radius and at 3 % of the diagonal) on every backend
// named, in one run, with the CPU side of each frame beside the frame time: what a second
// backend behind the same interface costs and saves.
//
//     rtgi-bench --backend-table [--backends gl,vulkan] [--frames N] [--size WxH] [--rounds R] [--out FILE]
//
// Each cell runs on every backend in turn, R rounds of N frames spread over the camera path,
// so a machine that slows down slows every backend alike; a cell is the median over its
// rounds of each round's median. Frame: wall time of renderFrame + finish. CPU side: the
// calling thread's CPU time in renderFrame, the draw and pass calls (FrameStats::submitSpread;
// on llvmpipe and lavapipe the device is the CPU too, on the driver's own threads). The report goes to
// standard output, and with --out into FILE too (whole, with the load average at start and end).
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "BenchExtensions.h"
#include "MachineLoad.h"
#include "ProgramOptions.h"
#include "core/Numbers.h"
#include "frames/Figure11.h"
#include "frames/FrameRig.h"
#include "scene/SceneFraming.h"

namespace rtgi::bench {
namespace {

struct Measured {
    double frameMs = 0, submitMs = 0;
};

std::string fmt(const char* f, double v) { return formatNumber(f, v); }

int runBackendTable(int argc, char** argv) {
    CLI::App app{"Figure 11 on every backend named, in one run, with each frame's CPU side.", "rtgi-bench --backend-table"};
    cli::setUp(app);
    bool mode = false;
    std::vector<std::string> backends{"gl", "vulkan"};
    int frames = 24, rounds = 3;
    std::uint32_t w = 512, h = 512;
    std::string out;
    app.add_flag("--backend-table", mode, "make this report")->required();
    app.add_option("--backends", backends, "backends to compare, comma-separated (default gl,vulkan)")->delimiter(',');
    app.add_option("--frames", frames, "timed frames a round, spread over the camera path")->check(CLI::Range(1, kPathFrames));
    app.add_option("--rounds", rounds, "rounds; every backend runs each cell once a round")->check(CLI::Range(1, 100));
    cli::addSizeOption(app, "--size", w, h, "frame size (default 512x512)");
    app.add_option("--out", out, "also write the report to FILE")->type_name("FILE");
    if (auto exit = cli::parse(app, argc, argv)) return *exit;

    std::vector<FrameRig*> rigs;
    for (const std::string& b : backends) {
        try {
            rigs.push_back(&FrameRig::get(b));
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rtgi-bench --backend-table: backend %s: %s\n", b.c_str(), e.what());
            return 1;
        }
    }
    const std::string loadStart = cli::loadAverageText();
    const int stride = std::max(1, kPathFrames / frames);
    // [scene][radius][column][backend]: each round's median.
    std::map<std::tuple<int, int, int, std::size_t>, std::vector<Measured>> cells;
    std::string absent;
    for (int round = 0; round < rounds; ++round)
        for (int r = 0; r < 3; ++r) {
            std::vector<BenchScene*> scenes;
            for (FrameRig* rig : rigs) scenes.push_back(rig->scene(kThesis[r].key));
            if (const auto missing = std::find(scenes.begin(), scenes.end(), nullptr); missing != scenes.end()) {
                const FrameRig* rig = rigs[std::size_t(missing - scenes.begin())];
                if (round == 0) absent += std::string("- ") + kThesis[r].name + ": " + rig->whyAbsent(kThesis[r].key) + "\n";
                continue;
            }
            const BenchScene* sibenik = rigs[0]->scene("sibenik");
            for (int t = 0; t < 2; ++t) {
                const float radius = (t == 0 ? thesisRadiusFraction(sibenik) : kAORadiusOfDiagonal) * scenes[0]->diagonal;
                for (int c = 0; c < kFigure11Columns; ++c)
                    for (std::size_t b = 0; b < rigs.size(); ++b) {
                        std::fprintf(stderr, "[backend-table] round %d: %s %s, %s radius, %s\n", round + 1, kThesis[r].name,
                                     kColumns[c], t == 0 ? "thesis" : "3 %", backends[b].c_str());
                        const FrameStats st = rigs[b]->run(*scenes[b], figure11Column(c), w, h,
                                                           {.warmup = 3, .frames = frames, .stride = stride, .radius = radius});
                        cells[{r, t, c, b}].push_back({st.medianMs, st.submitSpread.median});
                    }
            }
        }

    std::ostringstream md;
    md << "# Figure 11 on " << backends.size() << " backends\n\n"
       << "Made by `rtgi-bench --backend-table` (benchmarks/frames/BackendTable.cpp) at " << w << "x" << h << ", " << rounds
       << " rounds of " << frames << " frames spread over each camera path, the backends taking turns in every cell; load average "
       << "(1/5/15 min) " << loadStart << " at the start, " << cli::loadAverageText() << " at the end. Devices:";
    for (std::size_t b = 0; b < rigs.size(); ++b)
        md << (b ? ";" : "") << " " << backends[b] << ": " << rigs[b]->renderer() << ", " << rigs[b]->rendererVersion();
    md << ".\n\nEach cell: frame ms (median over rounds of each round's median, and the rounds' range), then the CPU side "
          "of the frame in ms: the calling thread's CPU time in the draw and pass calls, not the driver's worker threads "
          "(llvmpipe's GL does its vertex work and binning on the calling thread; lavapipe records a command buffer there).\n\n";
    for (int t = 0; t < 2; ++t) {
        md << "## " << (t == 0 ? "The thesis's AO radius" : "An AO radius of 3 % of the diagonal") << "\n\n| scene | SSAO |";
        for (const std::string& b : backends) md << " " << b << " frame ms | " << b << " CPU ms |";
        if (rigs.size() > 1) md << " " << backends[1] << " / " << backends[0] << " frame | CPU |";
        md << "\n|---|---|";
        for (std::size_t b = 0; b < rigs.size(); ++b) md << "---|---|";
        if (rigs.size() > 1) md << "---|---|";
        md << "\n";
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < kFigure11Columns; ++c) {
                if (!cells.count({r, t, c, 0})) continue;
                md << "| " << kThesis[r].name << " | " << kColumns[c] << " |";
                std::vector<Measured> med(rigs.size());
                for (std::size_t b = 0; b < rigs.size(); ++b) {
                    std::vector<double> f, s;
                    for (const Measured& m : cells[{r, t, c, b}]) f.push_back(m.frameMs), s.push_back(m.submitMs);
                    med[b] = {median(f), median(s)};
                    md << " " << fmt("%.1f", med[b].frameMs) << " (" << fmt("%.1f", *std::min_element(f.begin(), f.end())) << "–"
                       << fmt("%.1f", *std::max_element(f.begin(), f.end())) << ") | " << fmt("%.2f", med[b].submitMs) << " |";
                }
                if (rigs.size() > 1)
                    md << " " << fmt("%.2f", med[1].frameMs / med[0].frameMs) << " | " << fmt("%.2f", med[1].submitMs / med[0].submitMs)
                       << " |";
                md << "\n";
            }
        md << "\n";
    }
    if (!absent.empty()) md << "Not measured:\n" << absent;
    std::fputs(md.str().c_str(), stdout);
    if (!out.empty()) {
        std::ofstream f(out, std::ios::trunc);
        f << md.str();
        if (!f) {
            std::fprintf(stderr, "rtgi-bench --backend-table: cannot write %s\n", out.c_str());
            return 1;
        }
    }
    return 0;
}

const bool registered = addCustomMode({"--backend-table", runBackendTable});

} // namespace
} // namespace rtgi::bench
