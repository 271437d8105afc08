// Reference AO throughput: rays per second on a Cornell-box-like room (five walls, two
// blocks), 64x64 floor points, 256 cosine-weighted rays each (no adaptivity), so the
// number is comparable across machines and thread counts.
//
//     rtgi-bench --benchmark_filter=Reference
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "reference/ReferenceAO.h"
#include "reference/Sampler.h"

namespace {

using namespace rtgi::reference;

struct Room {
    std::vector<float> xyz;
    std::vector<std::uint32_t> idx;
    void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        const auto base = std::uint32_t(xyz.size() / 3);
        for (glm::vec3 v : {a, b, c, d}) xyz.insert(xyz.end(), {v.x, v.y, v.z});
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) idx.push_back(base + i);
    }
    void box(glm::vec3 lo, glm::vec3 hi) {
        const glm::vec3 v[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                                {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
        const int f[6][4] = {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 2, 6, 5}};
        for (const auto& q : f) quad(v[q[0]], v[q[1]], v[q[2]], v[q[3]]);
    }
};

// Unit room, y up, open at z = 1; blocks as in the Cornell box (axis-aligned here).
const glm::vec3 kTallLo(0.2f, 0.0f, 0.25f), kTallHi(0.5f, 0.6f, 0.55f);
const glm::vec3 kShortLo(0.6f, 0.0f, 0.5f), kShortHi(0.85f, 0.3f, 0.75f);

Room cornellRoom() {
    Room r;
    r.quad({0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}); // floor
    r.quad({0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1}); // ceiling
    r.quad({0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}); // back
    r.quad({0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1}); // left
    r.quad({1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}); // right
    r.box(kTallLo, kTallHi);
    r.box(kShortLo, kShortHi);
    return r;
}

bool inside(glm::vec3 p, glm::vec3 lo, glm::vec3 hi) {
    return p.x > lo.x && p.x < hi.x && p.z > lo.z && p.z < hi.z;
}

GBufferSamples floorGrid(int n) {
    GBufferSamples g;
    g.width = g.height = n;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const glm::vec3 p((float(x) + 0.5f) / float(n), 0.0f, (float(y) + 0.5f) / float(n));
            g.position.push_back(p);
            g.normal.push_back({0, 1, 0});
            g.covered.push_back(!inside(p, kTallLo, kTallHi) && !inside(p, kShortLo, kShortHi));
        }
    return g;
}

void BM_ReferenceAO_CornellFloor(benchmark::State& state) {
    const Room room = cornellRoom();
    const ReferenceScene scene(room.xyz, room.idx);
    const GBufferSamples g = floorGrid(64);
    ReferenceOptions o;
    o.radius = 0.5f;
    o.minRays = o.maxRays = 256;
    o.threads = int(state.range(0));
    std::uint64_t rays = 0;
    for (auto _ : state) {
        const ReferenceResult r = computeReferenceAO(scene, g, o);
        rays += r.totalRays;
        benchmark::DoNotOptimize(r.ao.data());
    }
    state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
    state.counters["threads"] = double(o.threads);
}
// Real time: the work runs on worker threads, not the benchmark's own.
BENCHMARK(BM_ReferenceAO_CornellFloor)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same rays one at a time through rtcOccluded1, to show what the 16-wide packets buy.
void BM_ReferenceAO_CornellFloorSingleRays(benchmark::State& state) {
    const Room room = cornellRoom();
    const ReferenceScene scene(room.xyz, room.idx);
    const GBufferSamples g = floorGrid(64);
    std::uint64_t rays = 0, hits = 0;
    for (auto _ : state) {
        for (std::size_t i = 0; i < g.position.size(); ++i) {
            if (!g.covered[i]) continue;
            const DirectionSampler s(i);
            const Basis b(g.normal[i]);
            const glm::vec3 origin = g.position[i] + 1e-4f * g.normal[i];
            for (std::uint32_t k = 0; k < 256; ++k)
                hits += scene.occluded(origin, b.toWorld(cosineHemisphere(s.point(k))), 1e-4f, 0.5f);
            rays += 256;
        }
    }
    benchmark::DoNotOptimize(hits);
    state.counters["rays/s"] = benchmark::Counter(double(rays), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ReferenceAO_CornellFloorSingleRays)->Unit(benchmark::kMillisecond);

} // namespace
