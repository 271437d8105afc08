// The engine's parallelFor (core/ParallelFor.h: its own threads, started per call, pieces
// handed out in index order) against oneTBB's tbb::parallel_for (a pool kept across calls,
// work stealing), on the loops the engine runs through parallelFor: the chunked OBJ parse
// of Sponza (count, read and finish passes over ~4 chunks a thread) and the 3DS mesh build
// of Sibenik (one piece a mesh, biggest first). Each case loads the whole model, as the
// demo does, so the serial parts of a load are in both times; a last case is the bare cost
// of one parallelFor call with trivial pieces.
//
// The two loops alternate iteration by iteration (so a change of machine load hits both);
// the iteration time is ours; counters: ours_ms and tbb_ms (best of the iterations) and
// tbb_over_ours = tbb_ms / ours_ms (above 1: ours is faster). Timings mean something only
// on a quiet machine:
//
//     rtgi-bench --benchmark_filter=Parallel --benchmark_min_time=2
//     RTGI_THREADS=2 rtgi-bench --benchmark_filter=Parallel     (both capped alike)
#include <benchmark/benchmark.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>

#include "core/Log.h"
#include "core/ParallelFor.h"
#include "model/ModelFactory.h"

#include "BenchPaths.h"

namespace {

namespace fs = std::filesystem;

fs::path scenes() { return rtgi::bench::scenesDir(); }

// parallelFor's contract on oneTBB: at most `threads` threads (an arena of that size when
// it is below TBB's own), one task a piece, and the lowest failing piece's exception:
// after a failure only pieces below it still run, so the lowest one always does.
void tbbPieceLoop(std::size_t count, rtgi::PieceRef piece, unsigned threads) {
    std::atomic<std::size_t> lowestFailed{count};
    std::mutex errorMutex;
    std::exception_ptr error;
    auto body = [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
            if (i > lowestFailed.load(std::memory_order_relaxed)) return;
            try {
                piece(i);
            } catch (...) {
                std::lock_guard lock(errorMutex);
                if (i < lowestFailed.load(std::memory_order_relaxed)) {
                    lowestFailed.store(i, std::memory_order_relaxed);
                    error = std::current_exception();
                }
            }
        }
    };
    auto run = [&] { tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count, 1), body, tbb::simple_partitioner()); };
    if (int(threads) >= tbb::this_task_arena::max_concurrency()) {
        run();
    } else {
        tbb::task_arena arena{int(threads)};
        arena.execute(run);
    }
    if (error) std::rethrow_exception(error);
}

double msOf(const std::function<void()>& f) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Runs `work` with each loop in turn every iteration; see the file comment for the counters.
void compareLoops(benchmark::State& state, const std::function<void()>& work) {
    double ours = 1e300, tbb = 1e300;
    bool tbbFirst = false;
    for (auto _ : state) {
        double oursNow = 0;
        auto runOurs = [&] {
            rtgi::setPieceLoop(nullptr);
            oursNow = msOf(work);
            ours = std::min(ours, oursNow);
        };
        auto runTbb = [&] {
            rtgi::setPieceLoop(tbbPieceLoop);
            tbb = std::min(tbb, msOf(work));
            rtgi::setPieceLoop(nullptr);
        };
        if (tbbFirst) runTbb(), runOurs();
        else runOurs(), runTbb();
        tbbFirst = !tbbFirst;
        state.SetIterationTime(oursNow / 1e3);
    }
    state.counters["ours_ms"] = ours;
    state.counters["tbb_ms"] = tbb;
    state.counters["tbb_over_ours"] = tbb / ours;
    state.counters["threads"] = rtgi::parallelThreads();
}

void BM_ParallelLoad(benchmark::State& state, const std::string& relative) {
    const fs::path path = scenes() / relative;
    if (!fs::exists(path)) {
        state.SkipWithError(("scene data absent: " + path.string()).c_str());
        return;
    }
    rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    compareLoops(state, [&] {
        rtgi::C3DModel m = rtgi::loadModel(path);
        benchmark::DoNotOptimize(m.vertices.data());
    });
}

// What a parallelFor costs beyond its pieces: four trivial pieces a thread.
void BM_ParallelCallCost(benchmark::State& state) {
    const std::size_t pieces = 4 * std::size_t(rtgi::parallelThreads());
    std::vector<std::atomic<int>> hits(pieces);
    compareLoops(state, [&] {
        for (int call = 0; call < 100; ++call)
            rtgi::parallelFor(pieces, [&](std::size_t i) { hits[i].fetch_add(1, std::memory_order_relaxed); });
    });
    state.counters["calls_per_iteration"] = 100;
}

BENCHMARK_CAPTURE(BM_ParallelLoad, ObjSponzaChunkedParse, std::string("sponza/sponza.obj"))
    ->Name("Parallel/ObjSponzaChunkedParse")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ParallelLoad, 3dsSibenikMeshBuild, std::string("sibenik-3ds/sibenik.3DS"))
    ->Name("Parallel/3dsSibenikMeshBuild")
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParallelCallCost)->Name("Parallel/CallCost100Calls")->UseManualTime()->Unit(benchmark::kMicrosecond);

} // namespace
