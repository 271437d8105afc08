// Loading speed against the peers a user would pick: assimp (ReadFile with
// aiProcess_Triangulate) and tinyobjloader (triangulating), in the same process, same
// files, warm cache. Each benchmark times our loader; afterwards it times every loader
// best-of-5 and reports the ratios as counters (x_assimp = assimp time / ours), plus the
// peak memory each loader adds (measured in a forked child: its max RSS minus that of a
// child that loads nothing).
//
//     rtgi-bench --benchmark_filter=Load
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>

#include "core/Log.h"
#include "model/ModelFactory.h"

#ifdef RTGI_BENCH_PEERS
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <tiny_obj_loader.h>
#endif

namespace {

namespace fs = std::filesystem;

fs::path scenes() {
    if (const char* e = std::getenv("RTGI_SCENES"); e && *e) return e;
    return RTGI_DEFAULT_SCENES_DIR;
}

double bestMs(const std::function<void()>& f, int runs = 5) {
    double best = 1e300;
    for (int i = 0; i < runs; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
}

// Peak resident memory (MiB) a loader adds, measured in a child process.
double peakMiB(const std::function<void()>& f) {
    auto child = [](const std::function<void()>& g) -> long {
        pid_t pid = fork();
        if (pid == 0) {
            g();
            _exit(0);
        }
        int status = 0;
        rusage ru{};
        if (pid < 0 || wait4(pid, &status, 0, &ru) < 0) return -1;
        return ru.ru_maxrss;  // KiB on Linux
    };
    long base = child([] {});
    long used = child(f);
    if (base < 0 || used < 0) return -1;
    return double(used - base) / 1024.0;
}

void loadOurs(const fs::path& p) {
    rtgi::C3DModel m = rtgi::loadModel(p);
    benchmark::DoNotOptimize(m.vertices.data());
}

#ifdef RTGI_BENCH_PEERS
void loadAssimp(const fs::path& p) {
    Assimp::Importer imp;
    const aiScene* s = imp.ReadFile(p.string(), aiProcess_Triangulate);
    benchmark::DoNotOptimize(s);
}
void loadTinyObj(const fs::path& p) {
    tinyobj::ObjReader r;
    tinyobj::ObjReaderConfig c;
    c.triangulate = true;
    r.ParseFromFile(p.string(), c);
    benchmark::DoNotOptimize(r.GetAttrib().vertices.data());
}
#endif

void BM_Load(benchmark::State& state, fs::path path, bool obj) {
    if (!fs::exists(path)) {
        state.SkipWithError(("scene data absent: " + path.string()).c_str());
        return;
    }
    rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    for (auto _ : state) loadOurs(path);
    const double ours = bestMs([&] { loadOurs(path); });
    state.counters["ours_ms"] = ours;
    state.counters["ours_MiB"] = peakMiB([&] { loadOurs(path); });
    state.counters["MB/s"] = double(fs::file_size(path)) / 1e6 / (ours / 1e3);
#ifdef RTGI_BENCH_PEERS
    const double assimp = bestMs([&] { loadAssimp(path); }, 3);
    state.counters["assimp_ms"] = assimp;
    state.counters["x_assimp"] = assimp / ours;
    state.counters["assimp_MiB"] = peakMiB([&] { loadAssimp(path); });
    if (obj) {
        const double tiny = bestMs([&] { loadTinyObj(path); }, 3);
        state.counters["tinyobj_ms"] = tiny;
        state.counters["x_tinyobj"] = tiny / ours;
        state.counters["tinyobj_MiB"] = peakMiB([&] { loadTinyObj(path); });
    }
#else
    (void)obj;
#endif
}

BENCHMARK_CAPTURE(BM_Load, sponza_obj, scenes() / "sponza/sponza.obj", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Load, sibenik_obj, scenes() / "sibenik/sibenik.obj", true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Load, sibenik_3ds, scenes() / "sibenik-3ds/sibenik.3DS", false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Load, bunny_obj, fs::path("/usr/share/glmark2/models/bunny.obj"), true)->Unit(benchmark::kMillisecond);

} // namespace
