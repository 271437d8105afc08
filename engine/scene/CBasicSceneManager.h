#pragma once
// Scene managers (thesis 4.2.2): own the scene graph and lights, decide which entities
// take part in which pass, and draw them with whatever pipeline a pass has bound.
//
//     CDefaultSceneManager scene(device);
//     scene.root().addChild("box").addEntity({.mesh = box});
//     scene.lights().push_back({.name = "sun", .position = {0, 10, 0}});
//     scene.update(time);                           // animators
//     auto items = scene.collect(Pass::Geometry);   // what this pass draws
//     ctx.setPipeline(gbufferPipeline);
//     scene.draw(ctx, items);                       // per-object constants + textures
//
// CBasicSceneManager is the abstract base; CDefaultSceneManager collects everything it
// holds, as the thesis's does. collect() never culls: its items are the scene as every
// point of view sees it (the ray-traced reference, tools). Culling is the draw's, and
// only where the caller passes the frustum it draws for:
//
//     const Frustum frustum = Frustum::of(camera, viewport.aspect());
//     scene.draw(ctx, items, &view, &motion, {.frustum = &frustum});
//     scene.lastDrawStats();                        // submeshes, draws, triangles, binds
//
// DrawOptions::order sorts the draws by material or nearest first (DrawOrder).
#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

#include <glm/glm.hpp>

#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CLight.h"
#include "scene/CSceneNode.h"
#include "scene/Frustum.h"
#include "scene/SceneConstants.h"

namespace rtgi {

class CCamera;
struct CViewport;

struct DrawItem {
    const CEntity* entity = nullptr;
    glm::mat4 world{1.0f};
};

// The order draw() issues static submeshes in. Opaque G-buffer output with a depth test
// does not depend on it, but for exactly equal depths (which of two wins); the cost may.
// On llvmpipe (rtgi-bench --culling-ab, docs/benchmarks.md) material order made Sponza's
// G-buffer pass slower than the submitted order in 16 of 17 rounds, and near first gained
// nothing for its 3.5x the draws: texture binds are cheap there (the GL driver skips a bind
// of what is bound); the order's effect on the rasterizer is what counts.
enum class DrawOrder {
    Submitted,     // items in order, each one's submeshes in order
    Material,      // by diffuse texture, then mesh: fewest texture and buffer binds; equal
                   // keys keep the submitted order
    FrontToBack,   // nearest box first, chunk by chunk (CMesh::Chunk), with a frustum (else
                   // Submitted): hidden fragments fail the depth test before they are
                   // shaded, which on a CPU rasterizer (llvmpipe) costs more than any bind
};

// How draw() and drawAnimated() issue their items.
struct DrawOptions {
    // Where given, a submesh (an MD2 entity: its box over every keyframe) whose box lies
    // wholly outside draws nothing, and of a submesh crossing its edge only the chunks
    // inside (CMesh::Chunk) draw, consecutive ones merged into one draw. Only for the
    // point of view the pass renders: what is outside its frustum cannot reach a pixel.
    const Frustum* frustum = nullptr;
    DrawOrder order = DrawOrder::Submitted;
};

// What the last draw() issued (drawAnimated() keeps its own: lastAnimatedDrawStats()).
struct DrawStats {
    std::size_t submeshes = 0;         // submeshes that drew at least one triangle
    std::size_t culledSubmeshes = 0;   // submeshes (of items with a mesh) that drew nothing
    std::size_t culledChunks = 0;      // chunks skipped inside submeshes that drew
    std::size_t draws = 0;             // drawIndexed calls
    std::size_t triangles = 0;
    std::size_t textureChanges = 0;    // draws binding another diffuse view than the draw before
    std::size_t meshChanges = 0;       // draws binding another vertex and index buffer
};

// What a pass that writes motion vectors keeps from one frame to the next: the last
// frame's camera and where each entity was. draw() and drawAnimated() put the last pose
// into ObjectConstants::previousModel and Md2Instance's previous fields and record this
// frame's; the pass sets `view` to this frame's camera after drawing:
//
//     scene.draw(ctx, items, &view, &motion);
//     scene.drawAnimated(ctx, animated, &view, gpuPipeline, cpuPipeline, &motion);
//     motion.view = view;
//
// An entity met for the first time (or after forget()) has not moved. Entities are known
// by address, so one removed and another made in its place may show one frame of motion
// that the history's depth test then rejects. The CPU animation path moves only by
// transform: its keyframe motion is not in the vectors.
struct MotionHistory {
    glm::dmat4 view{1.0};
    bool started = false;          // false: no last frame, nothing moved (view is ignored)
    std::unordered_map<const CEntity*, glm::mat4> world;
    struct Pose {
        glm::mat4 world{1.0f};
        glm::vec4 frames{0.0f};
    };
    std::unordered_map<const CEntity*, Pose> animated;
    void forget() { *this = {}; }
};

class CBasicSceneManager {
public:
    explicit CBasicSceneManager(render::CRenderDevice& device);
    virtual ~CBasicSceneManager();
    CBasicSceneManager(const CBasicSceneManager&) = delete;
    CBasicSceneManager& operator=(const CBasicSceneManager&) = delete;

    CSceneNode& root() { return root_; }
    std::vector<CLight>& lights() { return lights_; }
    const std::vector<CLight>& lights() const { return lights_; }

    // Runs node and light animators for this scene time.
    void update(double sceneTime);

    // The entities that take part in a pass (any of the bits in passMask).
    virtual std::vector<DrawItem> collect(std::uint32_t passMask) const = 0;

    // Constants every pass shares for this camera and viewport.
    FrameConstants frameConstants(const CCamera& camera, const CViewport& viewport, double sceneTime) const;

    // Draws items with the bound pipeline: object constants in slot Slot::ObjectBlock,
    // diffuse texture in Slot::DiffuseMap. Constants for all items go up in one update.
    // With `view`, object constants carry model-view (multiplied in double precision) in
    // place of model, for passes that work in eye space (the G-buffer).
    // With `motion`, each object's last pose goes with it (MotionHistory); culled items'
    // poses are recorded too, so an item coming into view has its true motion.
    // `options`: culling and order (DrawOptions); lastDrawStats() counts what was issued.
    void draw(render::CRenderContext& ctx, std::span<const DrawItem> items, const glm::dmat4* view = nullptr,
              MotionHistory* motion = nullptr, const DrawOptions& options = {});
    const DrawStats& lastDrawStats() const { return stats_; }

    // Animated (MD2) entities of a pass; collect() returns static meshes only.
    virtual std::vector<DrawItem> collectAnimated(std::uint32_t passMask) const;
    // Draws animated items at the scene time of the last update(). AnimationPath::Gpu binds
    // `gpuPipeline` (animatedMeshLayout, gbuffer_md2.vert) and draws each mesh's instances
    // in one instanced draw per submesh: one instance record each (model-view, normal
    // matrix, frameA, frameB, blend) in one upload. AnimationPath::Cpu interpolates on the
    // CPU (interpolateMd2), re-uploads the vertices into a Stream buffer and draws each
    // item with `cpuPipeline` (staticMeshLayout). `view` as for draw(). Leaves whichever
    // pipeline it used bound and the MD2 texture slots empty. options.frustum culls whole
    // entities by CAnimatedMesh::bounds() (every keyframe); their poses still go into
    // `motion`. Submesh counts, draws and triangles are in lastAnimatedDrawStats().
    void drawAnimated(render::CRenderContext& ctx, std::span<const DrawItem> items, const glm::dmat4* view,
                      render::PipelineHandle gpuPipeline, render::PipelineHandle cpuPipeline,
                      MotionHistory* motion = nullptr, const DrawOptions& options = {});
    const DrawStats& lastAnimatedDrawStats() const { return animatedStats_; }
    AnimationPath animationPath = AnimationPath::Gpu;
    double sceneTime() const { return sceneTime_; }

    std::size_t triangleCount() const;
    // Anisotropic filtering of material textures (0 or 1: off; default 4). Free on GPUs;
    // on llvmpipe 4x made Sponza's G-buffer pass about 3x slower (docs/benchmarks.md); the
    // demo picks the level by measuring it (apps/demo/AnisotropyProbe.h).
    void setMaterialAnisotropy(std::uint32_t maxAnisotropy);
    std::uint32_t materialAnisotropy() const { return materialAnisotropy_; }
    glm::vec3 ambient{1.0f};
    float ambientStrength = 0.35f;

protected:
    render::CRenderDevice& device_;
    CSceneNode root_{"root"};
    std::vector<CLight> lights_;

private:
    std::uint32_t materialAnisotropy_ = 4;
    void ensureObjectCapacity(std::size_t objects);
    void drawAnimatedItems(render::CRenderContext& ctx, std::span<const DrawItem> items, const glm::dmat4* view,
                           render::PipelineHandle gpuPipeline, render::PipelineHandle cpuPipeline,
                           MotionHistory* motion);
    DrawStats stats_, animatedStats_;
    // draw()'s work lists, kept to reuse their memory.
    struct SubmeshDraw {
        const CMesh* mesh;
        render::ShaderResourceViewHandle diffuse;   // invalid: untextured
        std::size_t record, firstRange, rangeCount;
        double depth;   // DrawOrder::FrontToBack: the nearest point's clip w + z
    };
    struct IndexRange {
        std::uint32_t first, count;
    };
    std::vector<SubmeshDraw> drawList_;
    std::vector<IndexRange> ranges_;
    render::BufferHandle objects_;
    std::size_t objectCapacity_ = 0;
    render::SamplerHandle materialSampler_;
    std::vector<std::byte> staging_;

    // Animated entities: their object constants, instance records and (CPU path) vertices.
    double sceneTime_ = 0.0;
    render::BufferHandle animObjects_, instances_, cpuVertices_;
    std::size_t animObjectCapacity_ = 0, instanceCapacity_ = 0, cpuVertexCapacity_ = 0;
    std::vector<std::byte> animStaging_;
    std::vector<Md2Instance> instanceStaging_;
    std::vector<Vertex> cpuStaging_, cpuScratch_;
};

class CDefaultSceneManager final : public CBasicSceneManager {
public:
    using CBasicSceneManager::CBasicSceneManager;
    std::vector<DrawItem> collect(std::uint32_t passMask) const override;
};

} // namespace rtgi
