// Frame-rate benchmarks: the thesis's Figure 11 scenes (Park, Sponza, Sibenik)
// x SSAO 8/16/32/32 blurred and HAAO near/far/combined, at 512x512 (the thesis's buffer)
// and 1280x720, along each scene's fixed camera path with a moving object and light.
//
//     rtgi-bench --benchmark_filter=Frame/Sponza           # Google Benchmark, json works
//     rtgi-bench --thesis-table --write docs/benchmarks.md  # the table and scaling report
//
// One iteration is one frame (render + finish), timed by wall clock and fed to Google
// Benchmark as manual time; the counters are medians over the iterations: the frame
// (median_ms, fps), the process's CPU time a frame over all threads (cpu_ms: what llvmpipe
// spends, less swayed by other load than wall time), each pass's GPU time from timer
// queries (gpu_<pass>_ms), and for SSAO the fetch-bound reference pass (fetch_ms,
// ao_vs_fetch = AO pass / fetch-bound pass).
// Scenes load once per process (FrameRig caches them). A scene whose data is absent is
// skipped with SkipWithError naming the file; RTGI_SCENES overrides the scenes folder.
#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

#include "ao/techniques/TechniqueRegistry.h"
#include "frames/FrameRig.h"
#include "frames/ProcessStats.h"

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

// The rig and a scene, or nullptr after marking the benchmark skipped (no EGL, no data).
BenchScene* sceneOrSkip(benchmark::State& state, const std::string& sceneKey, FrameRig*& rig) {
    try {
        rig = &FrameRig::get();
    } catch (const std::exception& e) {
        state.SkipWithError((std::string("no GL device: ") + e.what()).c_str());
        for (auto _ : state) {}
        return nullptr;
    }
    BenchScene* s = rig->scene(sceneKey);
    if (!s) {
        state.SkipWithError(("scene data absent: " + rig->whyAbsent(sceneKey)).c_str());
        for (auto _ : state) {}
    }
    return s;
}

double passMs(const std::vector<ao::PassTime>& times, const std::string& pass) {
    for (const auto& p : times)
        if (p.pass == pass) return p.ms;
    return 0.0;
}

void runFrameBenchmark(benchmark::State& state, std::string sceneKey, ao::AOSettings settings, std::uint32_t w,
                       std::uint32_t h) {
    FrameRig* rig = nullptr;
    BenchScene* s = sceneOrSkip(state, sceneKey, rig);
    if (!s) return;
    const bool ssao = settings.method == ao::AOMethod::SSAO;
    const std::size_t errorsBefore = rig->device().validation().count();
    for (int i = 0; i < 5; ++i) rig->frame(*s, settings, w, h, std::uint64_t(i), nullptr, nullptr);   // warm-up
    std::vector<double> wall, fetch;
    std::map<std::string, std::vector<double>> passes;
    std::vector<ao::PassTime> pt;
    std::vector<double> cpu;
    std::uint64_t index = 0;
    for (auto _ : state) {
        double fb = 0;
        const double cpuBefore = processCpuMs();
        const double ms = rig->frame(*s, settings, w, h, index++, &pt, ssao ? &fb : nullptr);
        cpu.push_back(processCpuMs() - cpuBefore);
        state.SetIterationTime(ms * 1e-3);
        wall.push_back(ms);
        if (ssao) fetch.push_back(fb);
        for (const auto& p : pt) passes[p.pass].push_back(p.ms);
        if (const ao::CSceneRays* rays = rig->sceneRays()) {
            const ao::SceneRaysStats& r = rays->stats();
            passes["bvh_cpu"].push_back(r.refitMs + r.topLevelMs + r.uploadMs);   // CPU, not GPU: named apart below
        }
    }
    const double med = median(wall);
    state.counters["median_ms"] = med;
    state.counters["fps"] = med > 0 ? 1000.0 / med : 0.0;
    state.counters["cpu_ms"] = median(cpu);
    state.counters["triangles"] = double(s->triangles);
    for (auto& [name, v] : passes) state.counters[(name == "bvh_cpu" ? "" : "gpu_") + name + "_ms"] = median(v);
    if (ssao && !fetch.empty()) {
        const double f = median(fetch), a = median(passes["ssao"]);
        state.counters["fetch_ms"] = f;
        if (f > 0) state.counters["ao_vs_fetch"] = a / f;
    }
    if (rig->device().validation().count() > errorsBefore)
        state.SkipWithError(("validation errors: " + std::string(render::id(rig->device().validation().errors().back()))).c_str());
    state.SetLabel(s->name + ", " + std::to_string(s->triangles) + " triangles, " + rig->renderer());
}

// A scene's GPU mesh welded and reordered (CMesh's default, model/MeshOptimization.h)
// against the same model uploaded in the file's order, AO off (the frame is the G-buffer
// and the composite), one frame of each in turn at the same path frame. Ratios
// (optimised / as loaded) are medians of the per-pair ratios: a shared machine's load
// moves both frames of a pair alike, so the ratio holds still where the times do not. The
// G-buffer timer reads back two frames late; strict A B A B keeps each reading with its side.
void runMeshOrderPair(benchmark::State& state, std::string sceneKey) {
    FrameRig* rig = nullptr;
    BenchScene* a = sceneOrSkip(state, sceneKey, rig);
    BenchScene* b = a ? sceneOrSkip(state, sceneKey + ":as-loaded", rig) : nullptr;
    if (!b) return;
    const ao::AOSettings settings{.method = ao::AOMethod::None};
    std::vector<ao::PassTime> pt;
    std::map<std::string, std::vector<double>> v;   // "<side>_<what>" and "<what>_ratio"
    std::uint64_t index = 0;
    for (int i = 0; i < 6; ++i) rig->frame(i % 2 ? *b : *a, settings, 512, 512, std::uint64_t(i / 2), nullptr, nullptr);
    for (auto _ : state) {
        double wall[2], cpu[2], gbuffer[2];
        for (int side = 0; side < 2; ++side) {
            const double cpuBefore = processCpuMs();
            wall[side] = rig->frame(side ? *b : *a, settings, 512, 512, index, &pt, nullptr);
            cpu[side] = processCpuMs() - cpuBefore;
            gbuffer[side] = passMs(pt, "gbuffer");
        }
        ++index;
        state.SetIterationTime((wall[0] + wall[1]) * 1e-3);
        for (auto [what, x] : {std::pair{"frame_ms", wall}, {"cpu_ms", cpu}, {"gbuffer_ms", gbuffer}}) {
            v[std::string("optimised_") + what].push_back(x[0]);
            v[std::string("asloaded_") + what].push_back(x[1]);
            if (x[1] > 0) v[std::string(what) + "_ratio"].push_back(x[0] / x[1]);
        }
    }
    for (auto& [name, x] : v) state.counters[name] = median(x);
    state.SetLabel(a->name + ", " + std::to_string(a->triangles) + " triangles, " + rig->renderer());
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
    // The GPU meshes' vertex order on and off (runMeshOrderPair):
    //     --benchmark_filter=MeshOrder/ --benchmark_repetitions=5
    for (const auto& [key, name] : {std::pair{"sponza", "Sponza"}, {"sibenik", "Sibenik"}})
        benchmark::RegisterBenchmark((std::string("MeshOrder/") + name + "/512x512").c_str(), runMeshOrderPair,
                                     std::string(key))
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
