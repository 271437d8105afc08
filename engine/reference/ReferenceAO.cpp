#include "reference/ReferenceAO.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/Error.h"
#include "core/Log.h"
#include "core/ParallelFor.h"
#include "reference/EmbreeScene.h"
#include "reference/PixelRays.h"
#include "reference/ReferenceCache.h"

namespace rtgi::reference {
namespace {

// Casts rays [first, first + count) of the pixel's sequence; returns how many hit.
std::uint32_t castRays(const ReferenceScene::Impl& scene, const PixelRays& px, std::uint32_t first,
                       std::uint32_t count) {
    std::uint32_t hits = 0;
    glm::vec3 dirs[16];
    for (std::uint32_t i = 0; i < count; i += 16) {
        const int n = int(std::min<std::uint32_t>(16, count - i));
        for (int j = 0; j < n; ++j) dirs[j] = px.direction(first + i + std::uint32_t(j));
        hits += std::uint32_t(std::popcount(scene.occluded16(px.origin, dirs, n, px.tnear, px.tfar)));
    }
    return hits;
}

void validateOptions(const ReferenceOptions& o) {
    if (!(std::isfinite(o.radius) && o.radius > 0.0f)) throw Error("computeReferenceAO", "radius must be finite and > 0");
    if (o.minRays < 1 || o.maxRays < o.minRays || o.maxRays > 65535)
        throw Error("computeReferenceAO", "need 1 <= minRays <= maxRays <= 65535 (got " + std::to_string(o.minRays) + ", " + std::to_string(o.maxRays) + ")");
    if (!(o.targetStdError >= 0.0f)) throw Error("computeReferenceAO", "targetStdError must be >= 0");
    if (!(std::isfinite(o.originOffset) && o.originOffset >= 0.0f)) throw Error("computeReferenceAO", "originOffset must be finite and >= 0");
    if (o.threads < 0) throw Error("computeReferenceAO", "threads must be >= 0");
}

} // namespace

GBufferSamples GBufferSamples::fromRGBA(int width, int height, std::span<const float> positionRGBA,
                                        std::span<const float> normalRGBA, std::span<const std::uint8_t> covered) {
    if (width < 0 || height < 0) throw Error("GBufferSamples::fromRGBA", "negative size");
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (positionRGBA.size() != 4 * n || normalRGBA.size() != 4 * n)
        throw Error("GBufferSamples::fromRGBA", "expected " + std::to_string(4 * n) + " floats for position and normal, got " +
                                                    std::to_string(positionRGBA.size()) + " and " + std::to_string(normalRGBA.size()));
    if (!covered.empty() && covered.size() != n)
        throw Error("GBufferSamples::fromRGBA", "mask has " + std::to_string(covered.size()) + " entries, expected " + std::to_string(n));
    GBufferSamples g;
    g.width = width;
    g.height = height;
    g.position.resize(n);
    g.normal.resize(n);
    g.covered.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        g.position[i] = {positionRGBA[4 * i], positionRGBA[4 * i + 1], positionRGBA[4 * i + 2]};
        g.normal[i] = {normalRGBA[4 * i], normalRGBA[4 * i + 1], normalRGBA[4 * i + 2]};
        g.covered[i] = covered.empty() ? std::uint8_t(positionRGBA[4 * i + 3] != 0.0f) : std::uint8_t(covered[i] != 0);
    }
    return g;
}

void GBufferSamples::validate() const {
    if (width < 0 || height < 0) throw Error("GBufferSamples", "negative size");
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (position.size() != n || normal.size() != n || covered.size() != n)
        throw Error("GBufferSamples", std::to_string(width) + "x" + std::to_string(height) + " needs " + std::to_string(n) +
                                          " entries in position, normal and covered (got " + std::to_string(position.size()) + ", " +
                                          std::to_string(normal.size()) + ", " + std::to_string(covered.size()) + ")");
}

float occlusionAt(const ReferenceScene& scene, glm::vec3 p, glm::vec3 n, float radius, int rays, std::uint64_t seed) {
    if (rays < 1) throw Error("occlusionAt", "rays must be >= 1");
    if (!(std::isfinite(radius) && radius > 0.0f)) throw Error("occlusionAt", "radius must be finite and > 0");
    std::optional<PixelRays> px;
    if (!preparePixel(p, n, radius, kDefaultOriginOffset, seed, px)) throw Error("occlusionAt", "non-finite position or zero normal");
    return float(castRays(scene.impl(), *px, 0, std::uint32_t(rays))) / float(rays);
}

ReferenceResult computeReferenceAO(const ReferenceScene& scene, const GBufferSamples& g, const ReferenceOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    g.validate();
    validateOptions(o);

    ReferenceResult r;
    r.width = g.width;
    r.height = g.height;
    r.key = referenceCacheKey(scene, g, o);
    std::filesystem::path cacheFile;
    if (!o.cacheDir.empty()) {
        cacheFile = referenceCachePath(o.cacheDir, r.key);
        if (loadReferenceCache(cacheFile, r.key, g.width, g.height, r)) {
            r.seconds = elapsed();
            if (o.progress) o.progress(1.0f);
            return r;
        }
    }

    const std::size_t n = g.position.size();
    r.ao.assign(n, 0.0f);
    r.stdError.assign(n, 0.0f);
    r.rays.assign(n, 0);
    const std::size_t coveredTotal = std::size_t(std::count_if(g.covered.begin(), g.covered.end(), [](std::uint8_t c) { return c != 0; }));

    constexpr std::size_t kChunk = 32; // pixels a work item: small enough to balance, big enough to amortise
    std::atomic<std::size_t> nextChunk{0}, coveredDone{0}, invalid{0};
    std::atomic<std::uint64_t> totalRays{0};
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::condition_variable finished;
    int running = 0;
    std::exception_ptr failure;
    const float target2 = o.targetStdError * o.targetStdError;
    const auto& impl = scene.impl();

    const auto work = [&] {
        try {
            std::uint64_t raysHere = 0;
            for (;;) {
                const std::size_t begin = nextChunk.fetch_add(1) * kChunk;
                if (begin >= n || cancel.load(std::memory_order_relaxed)) break;
                const std::size_t end = std::min(n, begin + kChunk);
                std::size_t coveredHere = 0;
                for (std::size_t i = begin; i < end; ++i) {
                    if (!g.covered[i]) continue;
                    ++coveredHere;
                    std::optional<PixelRays> px;
                    if (!preparePixel(g.position[i], g.normal[i], o.radius, o.originOffset, pixelSeed(o.seed, i), px)) {
                        invalid.fetch_add(1, std::memory_order_relaxed);
                        continue;
                    }
                    std::uint32_t count = 0, hits = 0;
                    double var = 0.0;
                    for (;;) {
                        const std::uint32_t batch = std::min<std::uint32_t>(std::uint32_t(o.minRays), std::uint32_t(o.maxRays) - count);
                        hits += castRays(impl, *px, count, batch);
                        count += batch;
                        // Laplace's rule keeps the estimate honest when a batch saw no hit (or only hits).
                        const double p = (hits + 1.0) / (count + 2.0);
                        var = p * (1.0 - p) / count;
                        if (count >= std::uint32_t(o.maxRays) || var < double(target2)) break;
                    }
                    r.ao[i] = float(hits) / float(count);
                    r.stdError[i] = float(std::sqrt(var));
                    r.rays[i] = std::uint16_t(count);
                    raysHere += count;
                }
                coveredDone.fetch_add(coveredHere, std::memory_order_relaxed);
            }
            totalRays.fetch_add(raysHere);
        } catch (...) {
            std::lock_guard lock(mutex);
            if (!failure) failure = std::current_exception();
            cancel = true;
        }
        std::lock_guard lock(mutex);
        --running;
        finished.notify_all();
    };

    int threads = o.threads > 0 ? o.threads : int(parallelThreads());
    threads = int(std::min<std::size_t>(std::size_t(threads), std::max<std::size_t>(1, (n + kChunk - 1) / kChunk)));
    std::vector<std::thread> pool;
    running = threads;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    bool userCancelled = false;
    {
        std::unique_lock lock(mutex);
        while (running > 0) {
            finished.wait_for(lock, std::chrono::milliseconds(50));
            if (o.progress && running > 0 && !userCancelled) {
                const float f = coveredTotal ? float(coveredDone.load()) / float(coveredTotal) : 1.0f;
                lock.unlock();
                const bool goOn = o.progress(std::min(f, 1.0f));
                lock.lock();
                if (!goOn) {
                    userCancelled = true;
                    cancel = true;
                }
            }
        }
    }
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);

    r.totalRays = totalRays.load();
    r.invalidPixels = invalid.load();
    r.status = userCancelled && coveredDone.load() < coveredTotal ? ReferenceStatus::Cancelled : ReferenceStatus::Complete;
    if (r.invalidPixels) logWarning("reference AO: " + std::to_string(r.invalidPixels) + " covered pixels have an unusable position or normal; skipped");
    if (r.status == ReferenceStatus::Complete && o.progress && !userCancelled) o.progress(1.0f);
    r.seconds = elapsed();
    if (r.status == ReferenceStatus::Complete && !cacheFile.empty()) {
        try {
            storeReferenceCache(cacheFile, r);
        } catch (const Error& e) {
            logWarning(std::string("reference AO: result not cached: ") + e.what());
        }
    }
    return r;
}

} // namespace rtgi::reference
