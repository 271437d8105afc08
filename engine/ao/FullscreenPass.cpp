#include "ao/FullscreenPass.h"

#include <array>
#include <memory>

#include "ao/AOConstants.h"
#include "core/Error.h"
#include "render/CShaderSource.h"

namespace rtgi::ao {
using namespace render;

ProgramHandle buildProgram(CRenderDevice& device, const CResourceManager& res, const char* vs, const char* fs,
                           const std::string& defines) {
    ProgramHandle p = device.createProgram(loadProgramSources(res, vs, fs, defines));
    if (!p) throw Error(std::string(vs) + " + " + fs, "shader program failed to build (see the log)");
    return p;
}

ProgramHandle buildFullscreenProgram(CRenderDevice& device, const CResourceManager& res, const char* fs,
                                     const std::string& defines) {
    return buildProgram(device, res, "fullscreen.vert", fs, defines);
}

PipelineDesc fullscreenPipeline(ProgramHandle p, const char* label) {
    PipelineDesc d{.program = p, .label = label};
    d.raster.cull = CullMode::None;
    d.depth.test = Toggle::Off;
    d.depth.write = Toggle::Off;
    return d;
}

void drawFullscreen(FGContext& c, PipelineHandle pipeline, RenderTargetViewHandle target, BufferHandle view,
                    BufferHandle own) {
    drawFullscreen(c.ctx, pipeline, target, view, own);
}

void drawFullscreen(CRenderContext& ctx, PipelineHandle pipeline, RenderTargetViewHandle target, BufferHandle view,
                    BufferHandle own) {
    drawFullscreen(ctx, pipeline, {target}, view, own);
}

void drawFullscreen(CRenderContext& ctx, PipelineHandle pipeline, std::initializer_list<RenderTargetViewHandle> targets,
                    BufferHandle view, BufferHandle own) {
    RenderPassDesc pass;
    for (RenderTargetViewHandle t : targets) pass.colors.push_back({.view = t});
    ctx.beginRenderPass(pass);
    ctx.setPipeline(pipeline);
    ctx.setUniformBuffer(kViewBlock, view);
    if (own) ctx.setUniformBuffer(kPassBlock, own);
    ctx.draw(3);
    ctx.endRenderPass();
}

FGResource addTexturePass(const AddPass& add, const std::string& name, FGResource input, std::uint32_t slot,
                          const FGTextureDesc& out, PipelineHandle pipeline, BufferHandle view) {
    // The pass's input and target, shared by its set-up (which runs inside add) and its
    // execution (each frame, for as long as the graph lives).
    auto io = std::make_shared<std::array<FGResource, 2>>(std::array<FGResource, 2>{input, {}});
    add(
        name,
        [io, out](FGBuilder& b) {
            b.read((*io)[0]);
            (*io)[1] = b.create(out);
        },
        [io, slot, pipeline, view](FGContext& c) {
            c.ctx.setShaderResource(slot, c.srv((*io)[0]));
            drawFullscreen(c, pipeline, c.rtv((*io)[1]), view);
            c.ctx.setShaderResource(slot, {});
        });
    return (*io)[1];
}

BufferHandle createConstantBuffer(CRenderDevice& device, std::size_t size, const char* label) {
    return device.createBuffer({.size = size, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .label = label});
}

} // namespace rtgi::ao
