#pragma once
// The simplest complete frame: every Geometry entity lit with Phong and point lights,
// straight into a colour + depth target. "--method none" of the demo, and the first real
// picture of the engine (the AO frame graph builds on the same scene manager).
//
//     CForwardRenderer forward(device, resources);
//     forward.render(ctx, scene, camera, viewport, {colorRtv, depthDsv}, time);
#include "core/CResourceManager.h"
#include "render/CRenderDevice.h"
#include "scene/CBasicSceneManager.h"

namespace rtgi {

struct RenderTargets {
    render::RenderTargetViewHandle color;
    render::DepthStencilViewHandle depth;
};

class CForwardRenderer {
public:
    CForwardRenderer(render::CRenderDevice& device, const CResourceManager& resources);
    ~CForwardRenderer();
    CForwardRenderer(const CForwardRenderer&) = delete;
    CForwardRenderer& operator=(const CForwardRenderer&) = delete;

    void render(render::CRenderContext& ctx, CBasicSceneManager& scene, const CCamera& camera,
                const CViewport& viewport, const RenderTargets& targets, double sceneTime);

    render::ClearColor background{0.62f, 0.72f, 0.85f, 1.0f};

private:
    render::CRenderDevice& device_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle frame_;
};

// The vertex layout of rtgi::Vertex (position, normal, uv at locations 0, 1, 2).
render::VertexLayout staticMeshLayout();

} // namespace rtgi
