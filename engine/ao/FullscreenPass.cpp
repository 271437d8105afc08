#include "ao/FullscreenPass.h"

#include "ao/AOConstants.h"
#include "core/Error.h"
#include "render/CShaderSource.h"

namespace rtgi::ao {
using namespace render;

ProgramHandle buildProgram(CRenderDevice& device, const CResourceManager& res, const char* vs, const char* fs) {
    ProgramHandle p = device.createProgram(loadProgramSources(res, vs, fs));
    if (!p) throw Error(std::string(vs) + " + " + fs, "shader program failed to build (see the log)");
    return p;
}

ProgramHandle buildFullscreenProgram(CRenderDevice& device, const CResourceManager& res, const char* fs) {
    return buildProgram(device, res, "fullscreen.vert", fs);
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
    c.ctx.beginRenderPass({.colors = {{.view = target}}});
    c.ctx.setPipeline(pipeline);
    c.ctx.setUniformBuffer(kViewBlock, view);
    if (own) c.ctx.setUniformBuffer(kPassBlock, own);
    c.ctx.draw(3);
    c.ctx.endRenderPass();
}

BufferHandle createConstantBuffer(CRenderDevice& device, std::size_t size, const char* label) {
    return device.createBuffer({.size = size, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .label = label});
}

} // namespace rtgi::ao
