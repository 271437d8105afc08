// The BVH's CPU work a frame (engine/bvh): the md2-crowd scene's characters at 64
// instances, each its own mesh tree refitted at its own interpolated keyframes (the
// positions the vertex shader makes, interpolateMd2), then the top level rebuilt over all
// of them; a mesh tree's build on Sponza, as a load would pay it; and the CPU walk of the
// layout against Embree's on Sponza.
//
//     rtgi-bench --benchmark_filter=Bvh
//
// BvhCrowdFrame/T: T = 1 is serial, T = 2 spreads the characters over parallelFor's
// threads. The benchmark's time is the whole frame (interpolate + refit + top level);
// counters: interpolate_ms and refit_ms (measured apart on the serial run only), tlas_ms,
// instances, triangles (refitted a frame), bytes_per_triangle (both levels, all arrays).
// Every frame also moves each instance a little, so the top level is built over new
// transforms as a moving crowd would make them.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <random>
#include <span>

#include <glm/gtc/matrix_transform.hpp>

#include "BenchPaths.h"
#include "bvh/BvhScene.h"
#include "bvh/TreeBuilder.h"   // the top level's two builders, compared
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "core/ParallelFor.h"
#include "model/CMd2Model.h"
#include "model/ModelFactory.h"
#include "reference/ReferenceScene.h"
#include "scene/MD2Animation.h"
#include "scene/SceneFile.h"

namespace rtgi::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

constexpr int kInstances = 64;

struct Crowd {
    struct Model {
        C3DModel model;
        std::vector<std::uint32_t> indices;
    };
    struct Character {
        const Model* model = nullptr;
        AnimationState animation;
        glm::mat4 place{1.0f};
        std::uint32_t mesh = 0;
        std::vector<glm::vec3> positions, normals;
    };
    std::map<std::filesystem::path, Model> models;
    std::vector<Character> characters;
    bvh::BvhScene scene;
    std::vector<bvh::InstanceDesc> instances;
    std::size_t triangles = 0;

    // The scene file's characters, repeated on a grid until there are 64, each with its own
    // phase (as rtgi-demo gives them).
    Crowd() {
        const SceneDescription d = parseSceneFile(CResourceManager::sourceTree() / "scenes" / "md2-crowd.json");
        std::vector<const SceneModel*> md2;
        for (const SceneModel& m : d.models)
            if (m.path.extension() == ".md2") md2.push_back(&m);
        if (md2.empty()) throw Error("md2-crowd.json", "no MD2 models");
        for (int i = 0; i < kInstances; ++i) {
            const SceneModel& m = *md2[std::size_t(i) % md2.size()];
            auto it = models.find(m.path);
            if (it == models.end()) {
                Model loaded{loadModel(m.path), {}};
                loaded.indices = loaded.model.renderArrays().indices;
                it = models.emplace(m.path, std::move(loaded)).first;
            }
            Character c;
            c.model = &it->second;
            const AnimationOptions options{.fps = 10.0f * (m.animation ? m.animation->speed : 1.0f), .startTime = 0.37 * i};
            c.animation = playMd2Animation(c.model->model.animations, m.animation ? m.animation->name : "stand",
                                           m.name, options);
            const int copy = i / int(md2.size());
            c.place = glm::translate(glm::mat4(1.0f), m.transform.translate + glm::vec3(float(copy % 4) * 10.0f, 0.0f, float(copy / 4) * 10.0f)) *
                      glm::mat4_cast(m.transform.rotate) * glm::scale(glm::mat4(1.0f), m.transform.scale);
            interpolateMd2(*c.model->model.keyframes, 0, 0, 0.0f, c.positions, c.normals);
            c.mesh = scene.addMesh(bvh::MeshBvh::build(c.positions, c.model->indices, m.name));
            triangles += c.model->indices.size() / 3;
            characters.push_back(std::move(c));
        }
        instances.resize(characters.size());
    }

    void refit(std::size_t i, double time) {
        Character& c = characters[i];
        const AnimationSample s = c.animation.sample(time);
        interpolateMd2(*c.model->model.keyframes, s.frameA, s.frameB, s.blend, c.positions, c.normals);
        scene.refitMesh(c.mesh, c.positions, c.model->indices);
    }

    void buildTopLevel(double time) {
        for (std::size_t i = 0; i < characters.size(); ++i) {
            const float sway = 0.1f * std::sin(float(time) + float(i));
            instances[i] = {characters[i].mesh, glm::translate(glm::mat4(1.0f), glm::vec3(sway, 0.0f, 0.0f)) * characters[i].place};
        }
        scene.buildTopLevel(instances);
    }
};

Crowd* crowd(benchmark::State& state) {
    static std::unique_ptr<Crowd> c;
    static std::string why;
    if (!c && why.empty()) {
        try {
            c = std::make_unique<Crowd>();
        } catch (const std::exception& e) {
            why = e.what();
        }
    }
    if (!c) state.SkipWithError(why.c_str());
    return c.get();
}

void BM_BvhCrowdFrame(benchmark::State& state) {
    Crowd* c = crowd(state);
    if (!c) return;
    const auto threads = unsigned(state.range(0));
    double time = 0.0, interpolate = 0.0, refit = 0.0, tlas = 0.0;
    std::int64_t frames = 0;
    for (auto _ : state) {
        time += 1.0 / 60.0;
        const auto t0 = Clock::now();
        if (threads == 1) {
            for (std::size_t i = 0; i < c->characters.size(); ++i) {
                Crowd::Character& ch = c->characters[i];
                const auto a = Clock::now();
                const AnimationSample s = ch.animation.sample(time);
                interpolateMd2(*ch.model->model.keyframes, s.frameA, s.frameB, s.blend, ch.positions, ch.normals);
                const auto b = Clock::now();
                c->scene.refitMesh(ch.mesh, ch.positions, ch.model->indices);
                interpolate += std::chrono::duration<double, std::milli>(b - a).count();
                refit += msSince(b);
            }
        } else {
            parallelFor(c->characters.size(), [&](std::size_t i) { c->refit(i, time); }, threads);
        }
        const auto t1 = Clock::now();
        c->buildTopLevel(time);
        tlas += msSince(t1);
        state.SetIterationTime(std::chrono::duration<double>(Clock::now() - t0).count());
        ++frames;
    }
    const double n = double(std::max<std::int64_t>(frames, 1));
    if (threads == 1) {
        state.counters["interpolate_ms"] = interpolate / n;
        state.counters["refit_ms"] = refit / n;
    }
    state.counters["tlas_ms"] = tlas / n;
    state.counters["instances"] = double(c->characters.size());
    state.counters["triangles"] = double(c->triangles);
    state.counters["bytes_per_triangle"] = double(c->scene.bytes()) / double(c->triangles);
}
BENCHMARK(BM_BvhCrowdFrame)->Arg(1)->Arg(2)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

// The top level's tree alone, over the crowd's 64 instance boxes: rtcBuildBVH (SAH, one
// instance a leaf, as a mesh tree is built) against our median split (TreeBuilder.h).
// Counter: box_tests, the surface-area estimate of the box tests a random line that
// crosses the root makes in the top level (each node's two child areas over the root's,
// summed): the tree's quality, for the shader's sake.
void BM_BvhTopLevelTree(benchmark::State& state) {
    Crowd* c = crowd(state);
    if (!c) return;
    const bool embree = state.range(0) == 1;
    c->buildTopLevel(0.0);
    std::vector<bvh::Box> boxes;
    for (const bvh::BvhNode& n : c->scene.topNodes()) {
        if (bvh::isLeaf(n.leftLink) && n.leftCount) boxes.push_back({n.leftMin, n.leftMax});
        if (bvh::isLeaf(n.rightLink) && n.rightCount) boxes.push_back({n.rightMin, n.rightMax});
    }
    bvh::BuiltTree tree;
    for (auto _ : state) {
        tree = embree ? bvh::buildTree(boxes, {.traversalCost = 1.0f, .intersectionCost = 4.0f, .maxLeafSize = 1}, "top")
                      : bvh::buildMedianTree(boxes);
        benchmark::DoNotOptimize(tree.nodes.data());
    }
    auto area = [](glm::vec3 lo, glm::vec3 hi) {
        const glm::vec3 d = glm::max(hi - lo, glm::vec3(0.0f));
        return double(d.x * d.y + d.y * d.z + d.z * d.x);
    };
    const bvh::Box root = bvh::rootBox(tree.nodes);
    double tests = 0.0;
    for (const bvh::BvhNode& n : tree.nodes) tests += area(n.leftMin, n.leftMax) + area(n.rightMin, n.rightMax);
    state.counters["box_tests"] = tests / area(root.min, root.max);
    state.counters["boxes"] = double(boxes.size());
    state.counters["depth"] = double(tree.depth);
}
BENCHMARK(BM_BvhTopLevelTree)->ArgName("embree")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond)->MinTime(0.5);

struct Sponza {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

const Sponza* sponza(benchmark::State& state) {
    static Sponza s;
    const std::filesystem::path path = std::filesystem::path(scenesDir()) / "sponza" / "sponza.obj";
    if (s.positions.empty()) {
        if (!std::filesystem::exists(path)) {
            state.SkipWithError((path.string() + " absent (set RTGI_SCENES)").c_str());
            return nullptr;
        }
        const RenderArrays a = loadModel(path).renderArrays();
        for (const Vertex& v : a.vertices) s.positions.push_back(v.position);
        s.indices = a.indices;
    }
    return &s;
}

void BM_BvhSponzaBuild(benchmark::State& state) {
    const Sponza* s = sponza(state);
    if (!s) return;
    const auto& [positions, indices] = *s;
    double bytesPerTriangle = 0.0;
    for (auto _ : state) {
        const bvh::MeshBvh tree = bvh::MeshBvh::build(positions, indices, "sponza.obj");
        bytesPerTriangle = tree.bytesPerTriangle();
        benchmark::DoNotOptimize(tree.nodes().data());
    }
    state.counters["triangles"] = double(indices.size() / 3);
    state.counters["bytes_per_triangle"] = bytesPerTriangle;
}
BENCHMARK(BM_BvhSponzaBuild)->Unit(benchmark::kMillisecond)->MinTime(1.0);

} // namespace
} // namespace rtgi::bench

namespace rtgi::bench {
namespace {

// The CPU walk of the GPU layout against Embree's own traversal (ReferenceScene, robust
// mode, one ray at a time) on the same 2^16 random rays in Sponza: AO-like segments of a
// tenth of the scene's diagonal, any hit. One thread. For the shader's sake the node count
// and box tests matter more than this CPU time; it is here to see a layout change's effect.
void BM_BvhSponzaOcclusionRays(benchmark::State& state) {
    const Sponza* s = sponza(state);
    if (!s) return;
    const bool ours = state.range(0) == 0;
    static const bvh::MeshBvh tree = bvh::MeshBvh::build(s->positions, s->indices, "sponza.obj");
    static const reference::ReferenceScene embree(std::span<const float>(&s->positions[0].x, 3 * s->positions.size()), s->indices);
    static const std::vector<std::pair<glm::vec3, glm::vec3>> rays = [&] {
        std::mt19937 rng(7);
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        const bvh::Box b = bvh::rootBox(tree.nodes());
        std::vector<std::pair<glm::vec3, glm::vec3>> r(1 << 16);
        for (auto& [o, d] : r) {
            o = b.min + (b.max - b.min) * glm::vec3(u(rng), u(rng), u(rng));
            const float z = 2.0f * u(rng) - 1.0f, phi = 6.2831853f * u(rng), q = std::sqrt(1.0f - z * z);
            d = glm::vec3(q * std::cos(phi), q * std::sin(phi), z) * 0.1f * glm::length(b.max - b.min);
        }
        return r;
    }();
    std::size_t hits = 0;
    for (auto _ : state)
        for (const auto& [o, d] : rays) hits += ours ? bvh::occluded(tree.view(), o, d, 0.0f, 1.0f) : embree.occluded(o, d, 0.0f, 1.0f);
    state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(rays.size()));
    state.counters["hit_fraction"] = double(hits) / double(std::max<std::int64_t>(1, state.iterations()) * std::int64_t(rays.size()));
}
BENCHMARK(BM_BvhSponzaOcclusionRays)->ArgName("embree")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

} // namespace
} // namespace rtgi::bench
