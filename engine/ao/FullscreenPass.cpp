#include "ao/FullscreenPass.h"

#include "ao/AOConstants.h"
#include "core/Error.h"
#include "render/CShaderSource.h"

namespace rtgi::ao {
using namespace render;

ProgramHandle buildProgram(CRenderDevice& device, const CResourceManager& res, const char* vs, const char* fs,
                           std::initializer_list<const char*> textures, const char* ownBlock) {
    ProgramDesc d = loadProgramSources(res, vs, fs);
    d.uniformBlocks[0] = {"Frame", Slot::FrameBlock};
    d.uniformBlocks[1] = {"Object", Slot::ObjectBlock};
    d.uniformBlocks[2] = {"AOView", kViewBlock};
    d.uniformBlocks[3] = {"Composite", kCompositeBlock};
    if (ownBlock) d.uniformBlocks[4] = {ownBlock, kPassBlock};
    std::uint32_t slot = 0;
    for (const char* t : textures) d.textures[slot] = {t, slot}, ++slot;
    ProgramHandle p = device.createProgram(d);
    if (!p) throw Error(std::string(vs) + " + " + fs, "shader program failed to build (see the log)");
    return p;
}

ProgramHandle buildFullscreenProgram(CRenderDevice& device, const CResourceManager& res, const char* fs,
                                     std::initializer_list<const char*> textures, const char* ownBlock) {
    return buildProgram(device, res, "fullscreen.vert", fs, textures, ownBlock);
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
    c.ctx.setRenderTargets({target});
    c.ctx.setViewport({});
    c.ctx.setPipeline(pipeline);
    c.ctx.setUniformBuffer(kViewBlock, view);
    if (own) c.ctx.setUniformBuffer(kPassBlock, own);
    c.ctx.draw(3);
}

BufferHandle createConstantBuffer(CRenderDevice& device, std::size_t size, const char* label) {
    return device.createBuffer({.size = size, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .label = label});
}

} // namespace rtgi::ao
