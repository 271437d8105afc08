#pragma once
// The scene as scene-space rays see it (--method rtao): every entity the G-buffer draws
// (Pass::Geometry: static meshes and MD2 entities) in a two-level BVH (engine/bvh/BvhScene.h),
// in the four storage buffers shaders/include/bvh.glsl reads.
//
//     CSceneRays rays(device);
//     rays.update(ctx, scene, camera.viewDouble(), sceneTime);   // every frame, before tracing
//     if (rays.ready()) rays.bind(ctx);                           // slots RTGI_BUF_BVH_*
//     ... a pass whose shader includes bvh.glsl ...
//     rays.unbind(ctx);
//
// View space. Each instance's transform is the camera's view times the entity's world
// transform (multiplied in double precision, as the G-buffer's model-view is), so a shader
// traces from the G-buffer's eye-space positions and normals as they are. The top level is
// rebuilt every frame anyway: the camera's move costs nothing more.
//
// What update() does:
//  - a mesh met for the first time has its tree built (MeshBvh::build, Embree's builder) on
//    a background thread; until every tree is in, ready() is false, stats().building says
//    how many are being built, and the meshes not yet built are not traced (on the first
//    frames after the method is chosen: nothing). With waitForBuild (tests, benchmarks,
//    rtgi-tradeoff) update() waits for them instead;
//  - each MD2 entity has a mesh of its own (two entities of one model play different
//    frames), refit whenever its pose changed at the pose the vertex shader draws
//    (CAnimatedMesh::interpolatePositions at the scene's time);
//  - the top level over every instance is rebuilt from this frame's transforms: an entity
//    moved in the scene graph is traced at its new place in the same frame;
//  - what changed goes up: the top level and the instances every frame, the trees' arrays
//    when a mesh came, went or was refit. A buffer is reallocated only when what it holds
//    outgrows it or shrinks under a quarter of it.
//
// Memory is what the scene requires while something traces it: CAORenderer holds a
// CSceneRays only while the method's module traces the scene (TechniqueModule::tracesScene),
// so a user of SSAO pays nothing for it. A mesh no entity draws any more is dropped at the
// next update. A mesh whose tree cannot be built (bad input the loaders let through) is
// logged with its name and traced as empty; an entity whose transform cannot be inverted
// (a zero scale) is left out of that frame's top level.
#include <cstddef>
#include <cstdint>
#include <future>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "bvh/BvhScene.h"
#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"
#include "scene/CBasicSceneManager.h"

namespace rtgi::ao {

struct SceneRaysStats {
    std::size_t meshes = 0;        // trees in the scene (one per static mesh, one per MD2 entity)
    std::size_t instances = 0;     // in this frame's top level
    std::size_t triangles = 0;     // in the trees
    std::size_t building = 0;      // trees still building in the background
    std::size_t bytes = 0;         // the four arrays (the GPU holds the same)
    double lastBuildMs = 0;        // wall time of the last background build, all its trees
    // This frame's CPU work, milliseconds: MD2 refits, the top level's build, the uploads.
    double refitMs = 0, topLevelMs = 0, uploadMs = 0;
};

// One line for an overlay: "scene BVH  building 2 trees" while they build, then
// "scene BVH  2 trees  14 triangles  1.2 KiB  top level 0.01 ms  MD2 refit 0.00 ms  upload 0.02 ms".
std::string describe(const SceneRaysStats& stats);

class CSceneRays {
public:
    explicit CSceneRays(render::CRenderDevice& device);
    ~CSceneRays();
    CSceneRays(const CSceneRays&) = delete;
    CSceneRays& operator=(const CSceneRays&) = delete;

    void update(render::CRenderContext& ctx, const CBasicSceneManager& scene, const glm::dmat4& view, double sceneTime);
    // Whether every mesh of the last update is built and on the GPU (an empty scene is ready);
    // bind() works either way: the meshes not yet built trace as nothing.
    bool ready() const { return ready_; }
    void bind(render::CRenderContext& ctx) const;
    void unbind(render::CRenderContext& ctx) const;

    // Waits for the background build where update() starts one.
    bool waitForBuild = false;

    const SceneRaysStats& stats() const { return stats_; }
    // The CPU copy of what the buffers hold (tests compare the two).
    const bvh::BvhScene& scene() const { return scene_; }
    // The four buffers in slot order (nodes, triangles, top nodes, instances); invalid until ready.
    struct Buffers {
        render::BufferHandle nodes, triangles, topNodes, instances;
    };
    Buffers buffers() const { return {arrays_[0].buffer, arrays_[1].buffer, arrays_[2].buffer, arrays_[3].buffer}; }

private:
    struct Mesh;
    // What a background build hands back.
    struct Built {
        const void* key;
        std::uint64_t serial;
        bvh::MeshBvh tree;
    };
    struct BuildResult {
        std::vector<Built> trees;
        double ms = 0;
    };
    struct Array {
        render::BufferHandle buffer;
        std::size_t capacity = 0, used = 0;
    };
    void gather(const CBasicSceneManager& scene, double sceneTime);
    void startBuilds();
    void collectBuilds(bool wait);
    void assemble();
    void refitPoses();
    void buildTopLevel(const glm::dmat4& view);
    void upload(render::CRenderContext& ctx, Array& array, const void* data, std::size_t bytes, const char* label);

    render::CRenderDevice& device_;
    std::unordered_map<const void*, std::unique_ptr<Mesh>> meshes_;
    std::vector<Mesh*> order_;          // meshes in scene_'s order
    std::future<BuildResult> pending_;
    bvh::BvhScene scene_;
    Array arrays_[4];
    bool assembled_ = false, treesDirty_ = false, ready_ = false;
    std::uint64_t serials_ = 0;
    SceneRaysStats stats_;
    struct Instance {
        const Mesh* mesh;
        glm::mat4 world;
    };
    std::vector<Instance> instances_;
};

} // namespace rtgi::ao
