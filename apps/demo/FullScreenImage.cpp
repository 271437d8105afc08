#include "FullScreenImage.h"

#include "core/Error.h"
#include "render/CShaderSource.h"
#include "slots.glsl"

namespace rtgi::demo {

FullScreenImage::FullScreenImage(render::CRenderDevice& device, const CResourceManager& resources, render::Filter filter,
                                 std::string label)
    : device_(device), resources_(resources), filter_(filter), label_(std::move(label)) {}

FullScreenImage::~FullScreenImage() {
    if (pipeline_) device_.destroyPipeline(pipeline_);
    if (program_) device_.destroyProgram(program_);
    if (sampler_) device_.destroySampler(sampler_);
}

void FullScreenImage::draw(render::CRenderContext& ctx, render::RenderTargetViewHandle target, render::ShaderResourceViewHandle image) {
    if (!pipeline_) {
        render::ProgramDesc pd = render::loadProgramSources(resources_, "fullscreen.vert", "image.frag");
        pd.label = label_;
        program_ = device_.createProgram(pd);
        if (!program_) throw Error("fullscreen.vert + image.frag", "shader program failed to build (see the log)");
        render::PipelineDesc d{.program = program_, .label = label_};
        d.raster.cull = render::CullMode::None;
        d.depth.test = render::Toggle::Off;
        d.depth.write = render::Toggle::Off;
        pipeline_ = device_.createPipeline(d);
        sampler_ = device_.createSampler({.minFilter = filter_, .magFilter = filter_, .addressU = render::AddressMode::ClampToEdge,
                                          .addressV = render::AddressMode::ClampToEdge, .label = label_});
        if (!pipeline_ || !sampler_) throw Error(label_, "cannot create the full-screen picture's pipeline");
    }
    ctx.beginRenderPass({.colors = {{.view = target}}});
    ctx.setPipeline(pipeline_);
    ctx.setShaderResource(RTGI_TEX_IMAGE, image, sampler_);
    ctx.draw(3);
    ctx.endRenderPass();
    ctx.setShaderResource(RTGI_TEX_IMAGE, {});
}

} // namespace rtgi::demo
