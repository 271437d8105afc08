// parallelFor: every piece once, errors as a serial loop would report them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "core/ParallelFor.h"

namespace rtgi {
namespace {

TEST(ParallelFor, EveryPieceRunsOnce) {
    for (std::size_t n : {0u, 1u, 2u, 7u, 1000u}) {
        std::vector<std::atomic<int>> runs(n);
        parallelFor(n, [&](std::size_t i) { runs[i].fetch_add(1); }, 4);
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "piece " << i << " of " << n;
    }
}

TEST(ParallelFor, UsesMoreThanOneThreadWhenAllowed) {
    if (parallelThreads() < 2) GTEST_SKIP() << "this machine (or RTGI_THREADS) allows one thread";
    std::mutex m;
    std::set<std::thread::id> seen;
    std::atomic<int> waiting{0};
    // Two pieces that each wait for the other: only two threads can finish them.
    parallelFor(2, [&](std::size_t) {
        {
            std::lock_guard lock(m);
            seen.insert(std::this_thread::get_id());
        }
        waiting.fetch_add(1);
        while (waiting.load() < 2) std::this_thread::yield();
    }, 2);
    EXPECT_EQ(seen.size(), 2u);
}

TEST(ParallelFor, TheLowestFailingPieceIsReported) {
    // Pieces 3 and 40 fail; 3 must win however the threads interleave.
    for (int round = 0; round < 20; ++round) {
        try {
            parallelFor(64, [&](std::size_t i) {
                if (i == 40) throw std::runtime_error("piece 40");
                if (i == 3) {
                    std::this_thread::sleep_for(std::chrono::milliseconds(1));
                    throw std::runtime_error("piece 3");
                }
            }, 4);
            FAIL() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_EQ(std::string(e.what()), "piece 3");
        }
    }
}

TEST(ParallelFor, OneThreadFromTheEnvironmentRunsInOrder) {
    const char* old = std::getenv("RTGI_THREADS");
    const std::string saved = old ? old : "";
    ::setenv("RTGI_THREADS", "1", 1);
    EXPECT_EQ(parallelThreads(), 1u);
    std::vector<std::size_t> order;
    parallelFor(5, [&](std::size_t i) { order.push_back(i); });  // no lock: one thread
    EXPECT_EQ(order, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
    if (old) ::setenv("RTGI_THREADS", saved.c_str(), 1);
    else ::unsetenv("RTGI_THREADS");
}

// A replacement loop (how bench_parallel.cpp runs the engine's loops on oneTBB): every
// parallelFor goes through it, until the engine's own is put back.
std::atomic<int> gInstalledLoopCalls{0};
void reverseSerialLoop(std::size_t count, PieceRef piece, unsigned threads) {
    EXPECT_GE(threads, 2u);
    gInstalledLoopCalls.fetch_add(1);
    for (std::size_t i = count; i-- > 0;) piece(i);
}

TEST(ParallelFor, AnInstalledPieceLoopRunsEveryPiece) {
    if (parallelThreads() < 2) GTEST_SKIP() << "this machine (or RTGI_THREADS) allows one thread: loops run inline";
    EXPECT_EQ(setPieceLoop(reverseSerialLoop), nullptr);
    std::vector<std::size_t> order;
    parallelFor(4, [&](std::size_t i) { order.push_back(i); }, 2);   // no lock: the loop is serial
    EXPECT_EQ(order, (std::vector<std::size_t>{3, 2, 1, 0}));
    EXPECT_EQ(gInstalledLoopCalls.load(), 1);
    EXPECT_EQ(setPieceLoop(nullptr), reverseSerialLoop);
    std::vector<std::atomic<int>> runs(8);
    parallelFor(8, [&](std::size_t i) { runs[i].fetch_add(1); }, 2);
    EXPECT_EQ(gInstalledLoopCalls.load(), 1) << "the engine's own loop is back";
    for (auto& r : runs) EXPECT_EQ(r.load(), 1);
}

} // namespace
} // namespace rtgi
