// Frame-rate benchmarks: the thesis's Figure 11 scenes (Park, Sponza, Sibenik)
// x SSAO 8/16/32/32 blurred and HAAO near/far/combined, at 512x512 (the thesis's buffer)
// and 1280x720, along each scene's fixed camera path with a moving object and light.
//
//     rtgi-bench --benchmark_filter=Frame/Sponza           # Google Benchmark, json works
//     rtgi-bench --thesis-table --write docs/benchmarks.md  # the table and scaling report
//
// One iteration is one frame (render + finish), timed by wall clock and fed to Google
// Benchmark as manual time; the counters are medians over the iterations: the frame
// (median_ms, fps), each pass's GPU time from timer queries (gpu_<pass>_ms), and for SSAO
// the fetch-bound reference pass (fetch_ms, ao_vs_fetch = AO pass / fetch-bound pass).
// Scenes load once per process (FrameRig caches them). A scene whose data is absent is
// skipped with SkipWithError naming the file; RTGI_SCENES overrides the scenes folder.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "ao/techniques/TechniqueRegistry.h"
#include "frames/FrameRig.h"

namespace rtgi::bench {
namespace {

struct MethodCase {
    std::string name;
    ao::AOSettings settings;
};

// Each technique's benchmark rows (ao/techniques/TechniqueRegistry.h).
const std::vector<MethodCase>& methods() {
    static const std::vector<MethodCase> m = [] {
        std::vector<MethodCase> out;
        for (const ao::BenchmarkRow& r : ao::benchmarkRows()) out.push_back({r.name, r.settings});
        return out;
    }();
    return m;
}

void runFrameBenchmark(benchmark::State& state, std::string sceneKey, ao::AOSettings settings, std::uint32_t w,
                       std::uint32_t h) {
    FrameRig* rig = nullptr;
    try {
        rig = &FrameRig::get();
    } catch (const std::exception& e) {
        state.SkipWithError((std::string("no GL device: ") + e.what()).c_str());
        for (auto _ : state) {}
        return;
    }
    BenchScene* s = rig->scene(sceneKey);
    if (!s) {
        state.SkipWithError(("scene data absent: " + rig->whyAbsent(sceneKey)).c_str());
        for (auto _ : state) {}
        return;
    }
    const bool ssao = settings.method == ao::AOMethod::SSAO;
    const std::size_t errorsBefore = rig->device().validation().count();
    for (int i = 0; i < 5; ++i) rig->frame(*s, settings, w, h, std::uint64_t(i), nullptr, nullptr);   // warm-up
    std::vector<double> wall, fetch;
    std::map<std::string, std::vector<double>> passes;
    std::vector<ao::PassTime> pt;
    std::uint64_t index = 0;
    for (auto _ : state) {
        double fb = 0;
        const double ms = rig->frame(*s, settings, w, h, index++, &pt, ssao ? &fb : nullptr);
        state.SetIterationTime(ms * 1e-3);
        wall.push_back(ms);
        if (ssao) fetch.push_back(fb);
        for (const auto& p : pt) passes[p.pass].push_back(p.ms);
    }
    const double med = median(wall);
    state.counters["median_ms"] = med;
    state.counters["fps"] = med > 0 ? 1000.0 / med : 0.0;
    state.counters["triangles"] = double(s->triangles);
    for (auto& [name, v] : passes) state.counters["gpu_" + name + "_ms"] = median(v);
    if (ssao && !fetch.empty()) {
        const double f = median(fetch), a = median(passes["ssao"]);
        state.counters["fetch_ms"] = f;
        if (f > 0) state.counters["ao_vs_fetch"] = a / f;
    }
    if (rig->device().validation().count() > errorsBefore)
        state.SkipWithError(("validation errors: " + std::string(render::id(rig->device().validation().errors().back()))).c_str());
    state.SetLabel(s->name + ", " + std::to_string(s->triangles) + " triangles, " + rig->renderer());
}

bool registerAll() {
    const std::pair<const char*, const char*> scenes[] = {{"park", "Park"}, {"sponza", "Sponza"}, {"sibenik", "Sibenik"}};
    const std::pair<std::uint32_t, std::uint32_t> sizes[] = {{512, 512}, {1280, 720}};
    for (const auto& [key, name] : scenes)
        for (const auto& m : methods())
            for (const auto& [w, h] : sizes) {
                const std::string id = std::string("Frame/") + name + "/" + m.name + "/" + std::to_string(w) + "x" +
                                       std::to_string(h);
                benchmark::RegisterBenchmark(id.c_str(), runFrameBenchmark, std::string(key), m.settings, w, h)
                    ->UseManualTime()
                    ->Unit(benchmark::kMillisecond);
            }
    // The GPU meshes' vertex order (model/MeshOptimization.h) on and off, SSAO 8 at 512x512:
    // "Frame/Sponza/SSAO8/512x512" against "Frame/SponzaAsLoaded/SSAO8/512x512". Interleave
    // them: --benchmark_filter='Frame/Sponza(AsLoaded)?/SSAO8/512'
    // --benchmark_repetitions=6 --benchmark_enable_random_interleaving=true.
    for (const auto& [key, name] : {std::pair{"sponza:as-loaded", "SponzaAsLoaded"}, {"sibenik:as-loaded", "SibenikAsLoaded"}})
        benchmark::RegisterBenchmark((std::string("Frame/") + name + "/" + methods()[0].name + "/512x512").c_str(),
                                     runFrameBenchmark, std::string(key), methods()[0].settings, 512u, 512u)
            ->UseManualTime()
            ->Unit(benchmark::kMillisecond);
    // The CI smoke case (tests/bench): built-in Park scene, tiny buffer, a few frames.
    benchmark::RegisterBenchmark("Frame/Smoke/Park/SSAO8/64x64", runFrameBenchmark, std::string("park"),
                                 methods()[0].settings, 64u, 64u)
        ->UseManualTime()
        ->Unit(benchmark::kMillisecond);
    return true;
}

const bool registered = registerAll();

} // namespace
} // namespace rtgi::bench
