#include "ao/CSceneRays.h"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <optional>

#include "slots.glsl"   // RTGI_BUF_BVH_*, shared with the shaders
#include "core/Error.h"
#include "core/Log.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CMesh.h"

namespace rtgi::ao {
using namespace render;

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

bool samePose(const AnimationSample& a, const AnimationSample& b) {
    return a.frameA == b.frameA && a.frameB == b.frameB && a.blend == b.blend;
}

constexpr std::uint32_t kSlots[4] = {RTGI_BUF_BVH_NODES, RTGI_BUF_BVH_TRIANGLES, RTGI_BUF_BVH_TOP_NODES,
                                     RTGI_BUF_BVH_INSTANCES};
constexpr const char* kLabels[4] = {"bvh.nodes", "bvh.triangles", "bvh.topNodes", "bvh.instances"};

} // namespace

// One tree: a static mesh's (shared by every entity drawing it) or an MD2 entity's own.
struct CSceneRays::Mesh {
    std::string name;
    std::uint64_t serial = 0;               // tells a rebuilt entry from the one a build was for
    std::weak_ptr<const void> owner;        // the CMesh or CAnimatedMesh it was made from
    const CAnimatedMesh* animated = nullptr;
    std::optional<bvh::MeshBvh> tree;       // empty while building
    bool queued = false, seen = false;
    std::uint32_t index = 0;                // in scene_
    // MD2: the pose this frame draws, and the one scene_'s copy of the tree holds.
    AnimationSample wanted;
    std::optional<AnimationSample> posed;
    // The build's inputs, until a build takes them.
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

// An empty array binds one empty node (both its leaves hold nothing) or 64 zero bytes: a
// storage binding cannot be empty, and the walk finds nothing in these.
const bvh::BvhNode kEmptyNode;
const std::byte kZeros[sizeof(bvh::BvhNode)]{};
const void* const kPads[4] = {&kEmptyNode, kZeros, &kEmptyNode, kZeros};

std::string describe(const SceneRaysStats& s) {
    char line[256];
    if (s.building > 0) {
        std::snprintf(line, sizeof line, "scene BVH  building %zu tree%s in the background (%zu traced)", s.building,
                      s.building == 1 ? "" : "s", s.meshes);
        return line;
    }
    std::snprintf(line, sizeof line, "scene BVH  %zu trees  %zu triangles  %.1f KiB  top level %.2f ms  MD2 refit %.2f ms  upload %.2f ms",
                  s.meshes, s.triangles, double(s.bytes) / 1024.0, s.topLevelMs, s.refitMs, s.uploadMs);
    return line;
}

CSceneRays::CSceneRays(CRenderDevice& device) : device_(device) {
    // Bindable from the start: before the first tree is in, the scene traces as empty.
    for (int i = 0; i < 4; ++i) {
        arrays_[i].buffer = device.createBuffer({.size = sizeof(bvh::BvhNode), .usage = BufferUsage::Dynamic,
                                                 .bind = Bind::Storage, .initialData = kPads[i], .label = kLabels[i]});
        arrays_[i].capacity = arrays_[i].used = sizeof(bvh::BvhNode);
    }
}

CSceneRays::~CSceneRays() {
    if (pending_.valid()) pending_.wait();
    for (Array& a : arrays_)
        if (a.buffer) device_.destroyBuffer(a.buffer);
}

void CSceneRays::update(CRenderContext& ctx, const CBasicSceneManager& scene, const glm::dmat4& view, double sceneTime) {
    stats_.refitMs = stats_.topLevelMs = stats_.uploadMs = 0;
    gather(scene, sceneTime);
    collectBuilds(false);
    startBuilds();
    while (waitForBuild && pending_.valid()) {
        collectBuilds(true);
        startBuilds();
    }
    stats_.building = 0;
    for (const auto& [key, m] : meshes_) stats_.building += !m->tree;
    ready_ = stats_.building == 0;
    // The meshes built so far are traced; the others join when their trees are in.
    if (!assembled_) assemble();
    refitPoses();
    buildTopLevel(view);

    const Clock::time_point t0 = Clock::now();
    auto put = [&](int i, const void* data, std::size_t bytes) {
        upload(ctx, arrays_[i], bytes ? data : kPads[i], bytes ? bytes : sizeof(bvh::BvhNode), kLabels[i]);
    };
    if (treesDirty_) {
        put(0, scene_.nodes().data(), scene_.nodes().size() * sizeof(bvh::BvhNode));
        put(1, scene_.triangles().data(), scene_.triangles().size() * sizeof(bvh::BvhTriangle));
        treesDirty_ = false;
    }
    put(2, scene_.topNodes().data(), scene_.topNodes().size() * sizeof(bvh::BvhNode));
    put(3, scene_.instances().data(), scene_.instances().size() * sizeof(bvh::BvhInstance));
    stats_.uploadMs = msSince(t0);
    stats_.bytes = scene_.bytes();
}

// Which meshes this frame draws, and where: new ones get an entry (built later), gone ones lose theirs.
void CSceneRays::gather(const CBasicSceneManager& scene, double sceneTime) {
    for (auto& [key, m] : meshes_) m->seen = false;
    instances_.clear();
    // The key's entry, and whether it is new (the caller then fills in what to build).
    auto entry = [&](const void* key, const std::shared_ptr<const void>& owner) -> std::pair<Mesh*, bool> {
        auto it = meshes_.find(key);
        // A key whose owner is gone is another object at the same address: a new entry.
        if (it != meshes_.end() && it->second->owner.lock() != owner) {
            meshes_.erase(it);
            assembled_ = false;
            it = meshes_.end();
        }
        if (it == meshes_.end()) {
            auto m = std::make_unique<Mesh>();
            m->serial = ++serials_;
            m->owner = owner;
            it = meshes_.emplace(key, std::move(m)).first;
            it->second->seen = true;
            return {it->second.get(), true};
        }
        it->second->seen = true;
        return {it->second.get(), false};
    };
    for (const DrawItem& item : scene.collect(Pass::Geometry)) {
        if (!item.entity || !item.entity->mesh) continue;
        const CMesh& mesh = *item.entity->mesh;
        const auto [m, fresh] = entry(&mesh, item.entity->mesh);
        if (fresh) {
            m->name = mesh.label();
            m->positions.reserve(mesh.cpuVertices().size());
            for (const Vertex& v : mesh.cpuVertices()) m->positions.push_back(v.position);
            m->indices = mesh.cpuIndices();
        }
        instances_.push_back({m, item.world});
    }
    for (const DrawItem& item : scene.collectAnimated(Pass::Geometry)) {
        if (!item.entity || !item.entity->animated) continue;
        const CAnimatedMesh& mesh = *item.entity->animated;
        const AnimationSample pose = item.entity->animation.sample(sceneTime);
        const auto [m, fresh] = entry(item.entity, item.entity->animated);
        if (fresh) {
            m->name = mesh.label();
            m->animated = &mesh;
            mesh.interpolatePositions(pose, m->positions);
            m->indices = mesh.cpuIndices();
        }
        m->wanted = pose;
        instances_.push_back({m, item.world});
    }
    for (auto it = meshes_.begin(); it != meshes_.end();) {
        if (it->second->seen) {
            ++it;
            continue;
        }
        it = meshes_.erase(it);
        assembled_ = false;
    }
}

// One background build at a time, of every mesh that has no tree and is not being built.
void CSceneRays::startBuilds() {
    if (pending_.valid()) return;
    struct Job {
        const void* key;
        std::uint64_t serial;
        std::string name;
        std::vector<glm::vec3> positions;
        std::vector<std::uint32_t> indices;
    };
    std::vector<Job> jobs;
    for (auto& [key, m] : meshes_) {
        if (m->tree || m->queued) continue;
        m->queued = true;
        jobs.push_back({key, m->serial, m->name, std::move(m->positions), std::move(m->indices)});
        m->positions = {};
        m->indices = {};
    }
    if (jobs.empty()) return;
    pending_ = std::async(std::launch::async, [jobs = std::move(jobs)]() {
        const Clock::time_point t0 = Clock::now();
        BuildResult r;
        std::vector<Built>& built = r.trees;
        for (const Job& j : jobs) {
            try {
                built.push_back({j.key, j.serial, bvh::MeshBvh::build(j.positions, j.indices, j.name)});
            } catch (const Error& e) {
                logError(std::string("scene rays: ") + e.what() + "; the mesh is traced as empty");
                built.push_back({j.key, j.serial, bvh::MeshBvh::build({}, {}, j.name)});
            }
        }
        r.ms = msSince(t0);
        return r;
    });
}

void CSceneRays::collectBuilds(bool wait) {
    if (!pending_.valid()) return;
    if (!wait && pending_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    BuildResult r = pending_.get();
    stats_.lastBuildMs = r.ms;
    for (Built& b : r.trees) {
        auto it = meshes_.find(b.key);
        if (it == meshes_.end() || it->second->serial != b.serial) continue;   // gone meanwhile
        it->second->tree = std::move(b.tree);
        it->second->queued = false;
        assembled_ = false;
    }
}

// A fresh BvhScene from every tree: after a mesh came or went.
void CSceneRays::assemble() {
    scene_ = {};
    order_.clear();
    stats_.triangles = 0;
    for (auto& [key, m] : meshes_) {
        if (!m->tree) continue;
        m->index = scene_.addMesh(*m->tree);
        m->posed = std::nullopt;   // the copy holds the build's pose
        order_.push_back(m.get());
        stats_.triangles += m->tree->triangleCount();
    }
    stats_.meshes = order_.size();
    assembled_ = true;
    treesDirty_ = true;
}

// MD2 meshes whose pose changed: refit at this frame's, as the vertex shader draws it.
void CSceneRays::refitPoses() {
    const Clock::time_point t0 = Clock::now();
    std::vector<glm::vec3> positions;
    for (Mesh* m : order_) {
        if (!m->animated || (m->posed && samePose(*m->posed, m->wanted))) continue;
        m->animated->interpolatePositions(m->wanted, positions);
        try {
            scene_.refitMesh(m->index, positions, m->animated->cpuIndices());
        } catch (const Error& e) {
            logError(std::string("scene rays: ") + e.what() + "; the mesh keeps its last pose");
        }
        m->posed = m->wanted;
        treesDirty_ = true;
    }
    stats_.refitMs = msSince(t0);
}

void CSceneRays::buildTopLevel(const glm::dmat4& view) {
    const Clock::time_point t0 = Clock::now();
    std::vector<bvh::InstanceDesc> descs;
    descs.reserve(instances_.size());
    for (const Instance& i : instances_) {
        if (!i.mesh->tree) continue;   // still building
        const glm::mat4 objectToView(view * glm::dmat4(i.world));
        if (bvh::traceableTransform(objectToView)) descs.push_back({i.mesh->index, objectToView});
    }
    try {
        scene_.buildTopLevel(descs);
    } catch (const Error& e) {
        logError(std::string("scene rays: ") + e.what() + "; the last frame's top level is traced");
    }
    stats_.instances = scene_.instances().size();
    stats_.topLevelMs = msSince(t0);
}

void CSceneRays::upload(CRenderContext& ctx, Array& a, const void* data, std::size_t bytes, const char* label) {
    if (!a.buffer || bytes > a.capacity || bytes < a.capacity / 4) {
        if (a.buffer) device_.destroyBuffer(a.buffer);
        a.buffer = device_.createBuffer(
            {.size = bytes, .usage = BufferUsage::Dynamic, .bind = Bind::Storage, .initialData = data, .label = label});
        a.capacity = bytes;
    } else {
        ctx.updateBuffer(a.buffer, data, bytes);
    }
    a.used = bytes;
}

void CSceneRays::bind(CRenderContext& ctx) const {
    for (int i = 0; i < 4; ++i) ctx.setStorageBuffer(kSlots[i], arrays_[i].buffer, 0, arrays_[i].used);
}

void CSceneRays::unbind(CRenderContext& ctx) const {
    for (std::uint32_t slot : kSlots) ctx.setStorageBuffer(slot, {});
}

} // namespace rtgi::ao
