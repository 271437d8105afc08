// rtgi-bench --culling-ab: what the G-buffer's frustum culling and draw order buy,
// measured A/B on the benchmark scenes' camera paths. Four configurations take turns in
// every round (everything drawn in submitted order, as before culling; culled; culled and
// sorted by material; culled and nearest first: DrawOrder), each
// a block of frames spread over the whole path after its own warm-up (so the timer
// queries, a frame or two behind, never mix two configurations), and the report gives
// per configuration the median over rounds of the G-buffer's GPU ms and the frame's wall
// ms, the process's CPU ms a frame (all threads: what a busy machine does not inflate),
// with what was drawn per frame and the load average before and after.
//
//     rtgi-bench --culling-ab [--scene sponza] [--rounds 5] [--frames 24] [--size 512x512] [--no-ao]
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <string>
#include <vector>

#include "BenchExtensions.h"
#include "ProgramOptions.h"
#include "core/Numbers.h"
#include "frames/FrameRig.h"
#include "frames/ProcessStats.h"

namespace rtgi::bench {
namespace {

struct Config {
    const char* name;
    bool cull;
    DrawOrder order;
};
constexpr Config kConfigs[] = {{"all, submitted", false, DrawOrder::Submitted},
                               {"culled, submitted", true, DrawOrder::Submitted},
                               {"culled, material", true, DrawOrder::Material},
                               {"culled, near first", true, DrawOrder::FrontToBack}};

int runCullingAB(int argc, char** argv) {
    CLI::App app{"G-buffer frustum culling and draw order, A/B on a benchmark camera path.", "rtgi-bench --culling-ab"};
    cli::setUp(app);
    bool mode = false;
    std::vector<std::string> scenes{"sponza"};
    int rounds = 5, frames = 24;
    std::uint32_t w = 512, h = 512;
    bool noAo = false;
    app.add_flag("--culling-ab", mode, "make this report")->required();
    app.add_option("--scene", scenes, "benchmark scenes (sponza, sibenik, park)");
    app.add_option("--rounds", rounds, "rounds; every configuration runs once a round")->check(CLI::Range(1, 100));
    app.add_option("--frames", frames, "timed frames per block, spread over the camera path")->check(CLI::Range(1, kPathFrames));
    cli::addSizeOption(app, "--size", w, h, "frame size (default 512x512)");
    app.add_flag("--no-ao", noAo, "frames without AO (G-buffer and composite only), so the G-buffer is most of the CPU time");
    if (auto code = cli::parse(app, argc, argv)) return *code;
    FrameRig* made = nullptr;
    try {
        made = &FrameRig::get();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rtgi-bench --culling-ab: no GL device: %s\n", e.what());
        return 1;
    }
    FrameRig& rig = *made;
    std::printf("renderer: %s\nload average at start: %s\n", rig.renderer().c_str(), loadAverage().c_str());
    const ao::AOSettings ssao{.method = noAo ? ao::AOMethod::None : ao::AOMethod::SSAO, .samples = 16};
    for (const std::string& key : scenes) {
        BenchScene* s = rig.scene(key);
        if (!s) {
            std::fprintf(stderr, "%s: %s\n", key.c_str(), rig.whyAbsent(key).c_str());
            return 1;
        }
        std::map<std::string, std::vector<double>> gbuffer, frame, cpu;
        std::map<std::string, FrameStats> last;
        for (int r = 0; r < rounds; ++r)
            for (const Config& c : kConfigs) {
                const RunOptions run{.frames = frames, .stride = std::max(1, kPathFrames / frames),
                                     .frustumCulling = c.cull, .drawOrder = c.order};
                const double cpu0 = processCpuMs();
                const FrameStats st = rig.run(*s, ssao, w, h, run);
                const double cpuMs = (processCpuMs() - cpu0) / double(run.warmup + run.frames);
                cpu[c.name].push_back(cpuMs);
                gbuffer[c.name].push_back(st.pass("gbuffer"));
                frame[c.name].push_back(st.medianMs);
                last[c.name] = st;
                std::printf("  round %d %-20s gbuffer %6.2f ms  frame %6.2f ms  CPU %6.2f ms a frame  (load %s)\n", r + 1,
                            c.name, st.pass("gbuffer"), st.medianMs, cpuMs, loadAverage().c_str());
            }
        std::printf("\n%s (%zu triangles), %ux%u, %s, %d rounds of %d frames, medians over rounds:\n", s->name.c_str(),
                    s->triangles, w, h, noAo ? "no AO" : "SSAO 16", rounds, frames);
        std::printf("| configuration | gbuffer GPU ms | frame ms | CPU ms a frame | submeshes drawn | culled | draws | triangles | texture changes |\n"
                    "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
        for (const Config& c : kConfigs) {
            const FrameStats& st = last[c.name];
            std::printf("| %s | %.2f | %.2f | %.2f | %.1f | %.1f | %.1f | %.0f | %.1f |\n", c.name, median(gbuffer[c.name]),
                        median(frame[c.name]), median(cpu[c.name]), st.submeshes, st.culledSubmeshes, st.draws, st.triangles, st.textureChanges);
        }
    }
    std::printf("\nload average at end: %s\n", loadAverage().c_str());
    return 0;
}

const bool registered = addCustomMode({"--culling-ab", runCullingAB});

} // namespace
} // namespace rtgi::bench
