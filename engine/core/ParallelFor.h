#pragma once
// Runs independent pieces of work on the machine's cores and waits for all of them.
//
//     rtgi::parallelFor(meshes.size(), [&](std::size_t i) { build(meshes[i]); });
//
// Pieces are handed out in index order from a shared counter, so uneven pieces balance;
// the calling thread works too, and at most parallelThreads() threads run (the machine's
// cores, or $RTGI_THREADS when set: RTGI_THREADS=1 makes every loop serial, which is how
// the tests compare the parallel result with the serial one).
//
// Errors are deterministic: when pieces throw, no new piece starts, the ones running
// finish, and the exception of the lowest-numbered failing piece is rethrown. Pieces are
// handed out in order, so that piece always ran: the caller sees the same error a serial
// loop would have thrown first.
//
// The loop that hands out the pieces can be replaced (setPieceLoop) by one with the same
// contract; benchmarks/bench_parallel.cpp runs the engine's real loops on oneTBB that way
// to compare the two. Without one, the engine's own loop below runs.
//
// Our own loop, kept because oneTBB is not faster on every loader: `rtgi-bench
// --benchmark_filter=Parallel` on 2 cores (load 0.6, 5 repetitions of 2 s) gave TBB's time
// over ours 0.91 for Sponza's chunked OBJ parse but 1.09 (spread 1.3 %) for Sibenik's 3DS
// mesh build; TBB's call itself is cheaper (0.14), which no loader feels at a handful of
// calls a load. Switch when TBB is no slower on both loaders.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <type_traits>
#include <vector>

namespace rtgi {

// How many threads a parallelFor may use: $RTGI_THREADS (1..256) or the core count.
inline unsigned parallelThreads() {
    if (const char* e = std::getenv("RTGI_THREADS"); e && *e) {
        const long n = std::strtol(e, nullptr, 10);
        if (n >= 1 && n <= 256) return unsigned(n);
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

// One piece of a parallelFor, called by index; what a PieceLoop is given.
struct PieceRef {
    void* piece;
    void (*run)(void* piece, std::size_t i);
    void operator()(std::size_t i) const { run(piece, i); }
};
// Runs piece(0) ... piece(count - 1) on at most `threads` threads (2 or more) and returns
// when all are done, with parallelFor's error contract.
using PieceLoop = void (*)(std::size_t count, PieceRef piece, unsigned threads);

namespace detail {
inline std::atomic<PieceLoop> installedPieceLoop{nullptr};
} // namespace detail

// Replaces the loop every later parallelFor uses (nullptr: the engine's own); returns the
// one it replaces. Set it while no parallelFor runs.
inline PieceLoop setPieceLoop(PieceLoop loop) { return detail::installedPieceLoop.exchange(loop); }

template <class Piece>
void parallelFor(std::size_t count, Piece&& piece, unsigned maxThreads = 0) {
    const unsigned limit = maxThreads ? std::min(maxThreads, parallelThreads()) : parallelThreads();
    const std::size_t threads = std::min<std::size_t>(limit, count);
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i) piece(i);
        return;
    }
    if (const PieceLoop loop = detail::installedPieceLoop.load(std::memory_order_relaxed)) {
        using P = std::remove_reference_t<Piece>;
        loop(count, PieceRef{const_cast<void*>(static_cast<const void*>(&piece)),
                             [](void* p, std::size_t i) { (*static_cast<P*>(p))(i); }},
             unsigned(threads));
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::mutex errorMutex;
    std::size_t errorIndex = count;
    std::exception_ptr error;
    auto work = [&] {
        for (;;) {
            if (failed.load(std::memory_order_relaxed)) return;
            const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
            if (i >= count) return;
            try {
                piece(i);
            } catch (...) {
                std::lock_guard lock(errorMutex);
                if (i < errorIndex) {
                    errorIndex = i;
                    error = std::current_exception();
                }
                failed.store(true, std::memory_order_relaxed);
            }
        }
    };
    std::vector<std::jthread> helpers;
    helpers.reserve(threads - 1);
    try {
        for (std::size_t t = 1; t < threads; ++t) helpers.emplace_back(work);
    } catch (const std::system_error&) {
        // No more threads to be had (a process limit): the ones started and this one
        // share the work.
    }
    work();
    helpers.clear();  // joins
    if (error) std::rethrow_exception(error);
}

} // namespace rtgi
