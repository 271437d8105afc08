// rtgi-bench --deinterleave-ab: what deinterleaved sampling (SSAO's deinterleave parameter,
// engine/ao/Deinterleave.h) costs or saves on the backend in use. For every scene, AO radius
// (the thesis's and 3 % of the diagonal) and sample count, the three builds take turns in
// every round (off: the interleaved pass; layers: 16 layers reading quarter-size depth
// layers; order: 16 layers reading the full depth), each a block of frames spread over the
// camera path after its own warm-up. A build's cost is its SSAO passes together: the depth
// split, the SSAO pass and the reinterleave (GPU ms, the median over the block); the report
// gives the median and the 25th-75th percentiles over rounds, and the load average.
//
//     rtgi-bench --deinterleave-ab [--scene sponza --scene sibenik] [--samples 8 --samples 16 --samples 32]
//                                  [--rounds 5] [--frames 12] [--size 512x512]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "BenchExtensions.h"
#include "ProgramOptions.h"
#include "ao/Deinterleave.h"
#include "frames/FrameRig.h"
#include "frames/ProcessStats.h"
#include "scene/SceneFraming.h"

namespace rtgi::bench {
namespace {

constexpr const char* kBuilds[] = {"off", "layers", "order"};   // the parameter's values, in order

struct Radius {
    const char* name;
    float fraction;   // of the scene's diagonal
};

// The SSAO passes of a frame together: split, AO, reinterleave (absent ones read 0).
double ssaoMs(const FrameStats& st) {
    return st.pass(std::string(ao::CDeinterleave::kSplitPass)) + st.pass("ssao") +
           st.pass(std::string(ao::CDeinterleave::kJoinPass));
}

int runDeinterleaveAB(int argc, char** argv) {
    CLI::App app{"SSAO interleaved vs deinterleaved, A/B on the benchmark camera paths.", "rtgi-bench --deinterleave-ab"};
    cli::setUp(app);
    bool mode = false;
    std::vector<std::string> scenes{"sponza", "sibenik"};
    std::vector<int> samples{8, 16, 32};
    int rounds = 5, frames = 12;
    app.add_flag("--deinterleave-ab", mode, "make this report")->required();
    app.add_option("--scene", scenes, "benchmark scenes (sponza, sibenik, park)");
    app.add_option("--samples", samples, "SSAO sample counts")->check(CLI::Range(1, 256));
    app.add_option("--rounds", rounds, "rounds; every build runs once a round")->check(CLI::Range(1, 100));
    app.add_option("--frames", frames, "timed frames per block, spread over the camera path")->check(CLI::Range(1, kPathFrames));
    std::string size = "512x512";
    app.add_option("--size", size, "frame size (default 512x512)")->check(cli::sizeWxH(1, 16384))->type_name("WxH");
    if (auto code = cli::parse(app, argc, argv)) return *code;
    const cli::Size frameSize = cli::toSize(size);   // checked above
    const std::uint32_t w = frameSize.width, h = frameSize.height;
    FrameRig* made = nullptr;
    try {
        made = &FrameRig::get();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rtgi-bench --deinterleave-ab: no GL device: %s\n", e.what());
        return 1;
    }
    FrameRig& rig = *made;
    std::printf("renderer: %s\nload average at start: %s\n", rig.renderer().c_str(), loadAverage().c_str());
    const Radius radii[] = {{"thesis radius", thesisRadiusFraction(rig.scene("sibenik"))},
                            {"3 % radius", kAORadiusOfDiagonal}};
    std::string table = "| scene | radius | samples | build | SSAO passes ms, median [25th-75th] | of off | split ms | join ms |\n"
                        "| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (const std::string& key : scenes) {
        BenchScene* s = rig.scene(key);
        if (!s) {
            std::fprintf(stderr, "%s: %s\n", key.c_str(), rig.whyAbsent(key).c_str());
            return 1;
        }
        for (const Radius& radius : radii)
            for (const int n : samples) {
                std::map<int, std::vector<double>> total, split, join;
                for (int r = 0; r < rounds; ++r)
                    for (int b = 0; b < int(std::size(kBuilds)); ++b) {
                        ao::AOSettings settings{.method = ao::AOMethod::SSAO, .samples = n};
                        settings.set("deinterleave", float(b));
                        const RunOptions run{.frames = frames, .stride = std::max(1, kPathFrames / frames),
                                             .radius = radius.fraction * s->diagonal};
                        const FrameStats st = rig.run(*s, settings, w, h, run);
                        total[b].push_back(ssaoMs(st));
                        split[b].push_back(st.pass(std::string(ao::CDeinterleave::kSplitPass)));
                        join[b].push_back(st.pass(std::string(ao::CDeinterleave::kJoinPass)));
                        std::printf("  %s, %s, %d samples, round %d, %-6s SSAO passes %6.2f ms  (load %s)\n", s->name.c_str(),
                                    radius.name, n, r + 1, kBuilds[b], total[b].back(), loadAverage().c_str());
                        std::fflush(stdout);
                    }
                const double offMedian = quartiles(total[0]).median;
                for (int b = 0; b < int(std::size(kBuilds)); ++b) {
                    const Quartiles q = quartiles(total[b]);
                    char row[256];
                    std::snprintf(row, sizeof row, "| %s | %s (%.2f) | %d | %s | %.2f [%.2f-%.2f] | %.2f | %.2f | %.2f |\n",
                                  s->name.c_str(), radius.name, radius.fraction * s->diagonal, n, kBuilds[b], q.median, q.q1,
                                  q.q3, q.median / std::max(offMedian, 1e-9), quartiles(split[b]).median,
                                  quartiles(join[b]).median);
                    table += row;
                }
            }
    }
    std::printf("\n%ux%u, %d rounds of %d frames, GPU ms (timer queries) of the SSAO passes a frame:\n%s", w, h, rounds, frames,
                table.c_str());
    std::printf("\nload average at end: %s\n", loadAverage().c_str());
    return 0;
}

const bool registered = addCustomMode({"--deinterleave-ab", runDeinterleaveAB});

} // namespace
} // namespace rtgi::bench
