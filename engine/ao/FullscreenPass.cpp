#include "ao/FullscreenPass.h"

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
    ctx.beginRenderPass({.colors = {{.view = target}}});
    ctx.setPipeline(pipeline);
    ctx.setUniformBuffer(kViewBlock, view);
    if (own) ctx.setUniformBuffer(kPassBlock, own);
    ctx.draw(3);
    ctx.endRenderPass();
}

BufferHandle createConstantBuffer(CRenderDevice& device, std::size_t size, const char* label) {
    return device.createBuffer({.size = size, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .label = label});
}

} // namespace rtgi::ao
