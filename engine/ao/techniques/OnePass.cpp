#include "ao/techniques/OnePass.h"

#include "ao/FullscreenPass.h"

namespace rtgi::ao {
using namespace render;

OnePassTechnique::OnePassTechnique(const TechniqueServices& s, std::string pass, std::string fragmentShader,
                                   std::size_t constantBytes)
    : s_(s), pass_(std::move(pass)), fragmentShader_(std::move(fragmentShader)) {
    constants_ = createConstantBuffer(s.device, constantBytes, ("ao." + pass_).c_str());
}

OnePassTechnique::~OnePassTechnique() {
    s_.device.destroyBuffer(constants_);
    if (pipeline_) s_.device.destroyPipeline(pipeline_);
    if (program_) s_.device.destroyProgram(program_);
}

FGResource OnePassTechnique::addPasses(const TechniqueGraph& g) {
    if (!program_) {
        program_ = buildFullscreenProgram(s_.device, s_.resources, fragmentShader_.c_str());
        pipeline_ = s_.device.createPipeline(fullscreenPipeline(program_, pass_.c_str()));
    }
    g.addPass(pass_,
        [&](FGBuilder& b) {
            b.read(g.normal);
            b.read(g.depth);
            normal_ = g.normal, depth_ = g.depth;
            raw_ = b.create({"ao.raw", g.aoWidth, g.aoHeight, Format::R16F});
        },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(normal_), s_.pointSampler);
            c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth_), s_.pointSampler);
            beforeDraw(c.ctx);
            drawFullscreen(c, pipeline_, c.rtv(raw_), s_.view, constants_);
            afterDraw(c.ctx);
        });
    return raw_;
}

} // namespace rtgi::ao
