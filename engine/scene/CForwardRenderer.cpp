#include "scene/CForwardRenderer.h"

#include "core/Error.h"
#include "render/CShaderSource.h"
#include "scene/CCamera.h"
#include "scene/CViewport.h"

namespace rtgi {
using namespace render;

VertexLayout staticMeshLayout() {
    VertexLayout l;
    l.attributes[0] = {VertexFormat::Float3, 0, offsetof(Vertex, position), 0};
    l.attributes[1] = {VertexFormat::Float3, 1, offsetof(Vertex, normal), 0};
    l.attributes[2] = {VertexFormat::Float2, 2, offsetof(Vertex, uv), 0};
    l.buffers[0] = {sizeof(Vertex), false};
    return l;
}

CForwardRenderer::CForwardRenderer(CRenderDevice& device, const CResourceManager& resources) : device_(device) {
    ProgramDesc desc = loadProgramSources(resources, "forward.vert", "forward.frag");
    desc.uniformBlocks[0] = {"Frame", Slot::FrameBlock};
    desc.uniformBlocks[1] = {"Object", Slot::ObjectBlock};
    desc.textures[0] = {"diffuseMap", Slot::DiffuseMap};
    program_ = device_.createProgram(desc);
    if (!program_) throw Error("forward.vert/forward.frag", "shader program failed to build (see the log)");
    pipeline_ = device_.createPipeline({.program = program_, .layout = staticMeshLayout(), .label = "forward"});
    frame_ = device_.createBuffer({.size = sizeof(FrameConstants), .usage = BufferUsage::Dynamic,
                                   .bind = Bind::Uniform, .label = "forward.frame"});
}

CForwardRenderer::~CForwardRenderer() {
    device_.destroyBuffer(frame_);
    device_.destroyPipeline(pipeline_);
    device_.destroyProgram(program_);
}

void CForwardRenderer::render(CRenderContext& ctx, CBasicSceneManager& scene, const CCamera& camera,
                              const CViewport& viewport, const RenderTargets& targets, double sceneTime) {
    FrameConstants f = scene.frameConstants(camera, viewport, sceneTime);
    ctx.updateBuffer(frame_, &f, sizeof f);
    ctx.setRenderTargets({targets.color}, targets.depth);
    ctx.setViewport({viewport.x, viewport.y, viewport.width, viewport.height});
    ctx.clearRenderTarget(targets.color, background);
    ctx.clearDepthStencil(targets.depth, 1.0f);
    ctx.setPipeline(pipeline_);
    ctx.setUniformBuffer(Slot::FrameBlock, frame_);
    auto items = scene.collect(Pass::Geometry);
    scene.draw(ctx, items);
}

} // namespace rtgi
