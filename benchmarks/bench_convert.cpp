// Converting a file as a user does: rtgi-convert against `assimp export` (assimp-utils),
// whole processes (posix_spawn + wait4, startup and exit included), same input, output to
// /tmp, both in the same run, alternating so both see the same machine load.
//   ours      rtgi-convert IN OUT --force --quiet (no --fsync: assimp does not sync either)
//   assimp    assimp export IN OUT
// Each iteration runs each tool once; the counters are best-of-iterations wall times, the
// CPU times (user + system, from wait4) of those runs, and the ratios x_assimp (wall) and
// x_assimp_cpu. On a shared, loaded machine the CPU ratio is the steadier of the two.
//
//     rtgi-bench --benchmark_filter=Convert --benchmark_min_time=5x
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

extern char** environ;

#include "BenchPaths.h"

namespace {

namespace fs = std::filesystem;

fs::path scenesDir() { return rtgi::bench::scenesDir(); }

struct Timing {
    bool ok = false;
    double wallMs = 0, cpuMs = 0;
};

// Runs argv[0] with stdout and stderr to /dev/null; ok when it exits 0.
Timing spawnTimed(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
    Timing t;
    const auto start = std::chrono::steady_clock::now();
    pid_t pid;
    int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    if (rc != 0) return t;
    int status = 0;
    struct rusage ru {};
    if (wait4(pid, &status, 0, &ru) < 0) return t;
    t.wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    t.cpuMs = (double(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) * 1e3) +
              (double(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) / 1e3);
    t.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    return t;
}

void convertBench(benchmark::State& state, const std::string& relIn, const std::string& outExt) {
    const fs::path in = scenesDir() / relIn;
    const std::string assimp = "/usr/bin/assimp";
    if (!fs::exists(in)) {
        state.SkipWithError(("scene data absent: " + in.string()).c_str());
        return;
    }
    if (!fs::exists(assimp)) {
        state.SkipWithError("assimp absent (install assimp-utils)");
        return;
    }
    const fs::path dir = fs::temp_directory_path() / ("rtgi-bench-convert-" + std::to_string(::getpid()));
    fs::create_directories(dir);
    const std::string ours = (dir / ("ours" + outExt)).string(), theirs = (dir / ("assimp" + outExt)).string();
    const std::vector<std::string> oursArgs{rtgi::bench::convertPath(), in.string(), ours, "--force", "--quiet"};
    const std::vector<std::string> theirArgs{assimp, "export", in.string(), theirs};
    // Warm the page cache and check both work.
    if (!spawnTimed(oursArgs).ok || !spawnTimed(theirArgs).ok) {
        state.SkipWithError("a converter failed on the input");
        fs::remove_all(dir);
        return;
    }
    Timing bestOurs{true, 1e300, 0}, bestTheirs{true, 1e300, 0};
    for (auto _ : state) {
        Timing a = spawnTimed(oursArgs);
        Timing b = spawnTimed(theirArgs);
        if (!a.ok || !b.ok) {
            state.SkipWithError("a converter failed during timing");
            break;
        }
        if (a.wallMs < bestOurs.wallMs) bestOurs = a;
        if (b.wallMs < bestTheirs.wallMs) bestTheirs = b;
        state.SetIterationTime((a.wallMs + b.wallMs) / 1e3);
    }
    state.counters["ours_ms"] = bestOurs.wallMs;
    state.counters["ours_cpu_ms"] = bestOurs.cpuMs;
    state.counters["assimp_ms"] = bestTheirs.wallMs;
    state.counters["assimp_cpu_ms"] = bestTheirs.cpuMs;
    state.counters["x_assimp"] = bestTheirs.wallMs / bestOurs.wallMs;
    state.counters["x_assimp_cpu"] = bestTheirs.cpuMs / bestOurs.cpuMs;
    std::error_code ec;
    fs::remove_all(dir, ec);
}

void BM_ConvertSibenik3dsToObj(benchmark::State& s) { convertBench(s, "sibenik-3ds/sibenik.3DS", ".obj"); }
void BM_ConvertSponzaObjToPly(benchmark::State& s) { convertBench(s, "sponza/sponza.obj", ".ply"); }

} // namespace

BENCHMARK(BM_ConvertSibenik3dsToObj)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
BENCHMARK(BM_ConvertSponzaObjToPly)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(5);
