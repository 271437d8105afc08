// Loading speed against the peers a user would pick, same files, same process, warm
// page cache for everyone (each file is read once before any timing):
//   ours      rtgi::loadModel(path): parse, triangulate, normals (none of the benchmark
//             OBJ files has vn, so all are computed), vertex dedupe into the final
//             interleaved vertex + per-material index arrays, MTL/3DS materials, and
//             texture paths resolved on disk. validate() included.
//   assimp    Importer::ReadFile(path, aiProcess_Triangulate): what a user asks for to
//             render; assimp's OBJ importer also reads the MTL, its output has no normals
//             when the file has none (we compute them, which is extra work on our side).
//   tinyobj   ObjReader::ParseFromFile with triangulate = true (also reads the MTL; no
//             normals computed, no vertex dedupe, no render arrays).
// Each benchmark times our loader in Google Benchmark's loop (warm: the allocator's
// memory is reused across iterations, as in an app loading several models), then every
// loader best-of-5 and reports the ratios (x_assimp = assimp time / ours). Cold numbers
// and peak memory come from a freshly spawned rtgi-bench per loader (hidden mode
// --loader-child): *_cold_ms is its first and only load in a new process (fresh pages,
// page faults included), *_peak_MiB is that process's VmHWM minus the VmHWM of a child
// that loads nothing (libraries and the file mapping of the benchmark itself).
//
//     rtgi-bench --benchmark_filter=Load
//     rtgi-bench --loader-child ours|assimp|tinyobj|none PATH [REPEAT]   (prints key=value)
#include <benchmark/benchmark.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>

#include "BenchExtensions.h"
#include "BenchPaths.h"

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

fs::path scenes() { return rtgi::bench::scenesDir(); }

double bestMs(const std::function<void()>& f, int runs = 5) {
    double best = 1e300;
    for (int i = 0; i < runs; ++i) {
        auto t0 = std::chrono::steady_clock::now();
        f();
        best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return best;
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

long vmHwmKiB() {
    std::ifstream f("/proc/self/status");
    std::string line;
    while (std::getline(f, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::atol(line.c_str() + 6);
    return -1;
}

// rtgi-bench --loader-child WHICH PATH [REPEAT]: loads PATH with one loader in this fresh
// process, prints "first_ms=.. best_ms=.. hwm_kib=..". The peak is read after the first
// load, before any repeat.
int loaderChild(int argc, char** argv) {
    int i = 1;
    while (i < argc && std::string_view(argv[i]) != "--loader-child") ++i;
    if (i + 2 >= argc) {
        std::fprintf(stderr, "usage: rtgi-bench --loader-child ours|assimp|tinyobj|none PATH [REPEAT]\n");
        return 2;
    }
    const std::string which = argv[i + 1];
    const fs::path path = argv[i + 2];
    const int repeat = i + 3 < argc ? std::atoi(argv[i + 3]) : 1;
    rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    std::function<void()> f;
    if (which == "ours") f = [&] { loadOurs(path); };
#ifdef RTGI_BENCH_PEERS
    else if (which == "assimp") f = [&] { loadAssimp(path); };
    else if (which == "tinyobj") f = [&] { loadTinyObj(path); };
#endif
    else if (which == "none") f = [] {};
    else {
        std::fprintf(stderr, "unknown loader %s\n", which.c_str());
        return 2;
    }
    try {
        auto t0 = std::chrono::steady_clock::now();
        f();
        const double first = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        const long hwm = vmHwmKiB();
        const double best = repeat > 1 ? std::min(first, bestMs(f, repeat - 1)) : first;
        std::printf("first_ms=%.3f best_ms=%.3f hwm_kib=%ld\n", first, best, hwm);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
    return 0;
}
const bool registered = rtgi::bench::addCustomMode({"--loader-child", loaderChild});

// Runs `rtgi-bench --loader-child which path` in a new process; its key=value output.
std::map<std::string, double> spawnChild(const std::string& which, const fs::path& path) {
    std::map<std::string, double> out;
    int fds[2];
    if (pipe(fds) != 0) return out;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    std::string exe = fs::read_symlink("/proc/self/exe").string();
    std::string ps = path.string();
    char* args[] = {exe.data(), const_cast<char*>("--loader-child"), const_cast<char*>(which.c_str()), ps.data(), nullptr};
    pid_t pid = -1;
    int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, args, environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    std::string text;
    char buf[256];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0) text.append(buf, std::size_t(n));
    close(fds[0]);
    int status = 0;
    if (rc != 0 || waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) return {};
    std::istringstream in(text);
    std::string kv;
    while (in >> kv)
        if (auto eq = kv.find('='); eq != std::string::npos) out[kv.substr(0, eq)] = std::atof(kv.c_str() + eq + 1);
    return out;
}

// Cold time and added peak memory of one loader, each in a fresh process; the baseline
// is the smaller VmHWM of two children that load nothing.
void coldCounters(benchmark::State& state, const std::string& which, const fs::path& path, double baseKiB) {
    auto r = spawnChild(which, path);
    if (r.empty() || baseKiB < 0) return;
    state.counters[which + "_cold_ms"] = r["first_ms"];
    state.counters[which + "_peak_MiB"] = (r["hwm_kib"] - baseKiB) / 1024.0;
}

void BM_Load(benchmark::State& state, fs::path path, bool obj) {
    if (!fs::exists(path)) {
        state.SkipWithError(("scene data absent: " + path.string()).c_str());
        return;
    }
    rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    {  // warm the page cache for every loader alike
        std::ifstream f(path, std::ios::binary);
        std::vector<char> buf(1 << 20);
        while (f.read(buf.data(), std::streamsize(buf.size())) || f.gcount() > 0) {}
    }
    for (auto _ : state) loadOurs(path);
    const double ours = bestMs([&] { loadOurs(path); });
    state.counters["ours_ms"] = ours;
    double base = -1;
    for (int i = 0; i < 2; ++i)
        if (auto r = spawnChild("none", path); !r.empty())
            base = base < 0 ? r["hwm_kib"] : std::min(base, r["hwm_kib"]);
    coldCounters(state, "ours", path, base);
    state.counters["MB/s"] = double(fs::file_size(path)) / 1e6 / (ours / 1e3);
#ifdef RTGI_BENCH_PEERS
    const double assimp = bestMs([&] { loadAssimp(path); });
    state.counters["assimp_ms"] = assimp;
    state.counters["x_assimp"] = assimp / ours;
    coldCounters(state, "assimp", path, base);
    if (obj) {
        const double tiny = bestMs([&] { loadTinyObj(path); });
        state.counters["tinyobj_ms"] = tiny;
        state.counters["x_tinyobj"] = tiny / ours;
        coldCounters(state, "tinyobj", path, base);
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
