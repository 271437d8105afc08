#include "ao/techniques/OnePass.h"

#include "ao/FullscreenPass.h"
#include "ao/NearestSurfaceChain.h"

namespace rtgi::ao {
using namespace render;

OnePassTechnique::OnePassTechnique(const TechniqueServices& s, std::string pass, std::string fragmentShader,
                                   std::size_t constantBytes, ScreenBound bound)
    : s_(s), pass_(std::move(pass)), fragmentShader_(std::move(fragmentShader)) {
    constants_ = createConstantBuffer(s.device, constantBytes, ("ao." + pass_).c_str());
    screenBound_ = bound == ScreenBound::Yes;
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
    boundLevels_ = 0;
    if (screenBound_ && usesScreenBound(g.settings)) {
        // Its programs too are built on first use, as the technique's own.
        if (!bound_) bound_ = std::make_unique<CNearestSurfaceChain>(s_.device, s_.resources, s_.view);
        const CNearestSurfaceChain::Resources r = bound_->addPasses(g.addPass, g.normal, g.depth, g.width, g.height);
        boundLevel0_ = r.level0, boundChain_ = r.chain, boundLevels_ = r.levels;
    }
    g.addPass(pass_,
        [&](FGBuilder& b) {
            b.read(g.normal);
            b.read(g.depth);
            if (boundLevels_ > 0) {
                b.read(boundLevel0_);
                if (boundChain_.index != boundLevel0_.index) b.read(boundChain_);
            }
            normal_ = g.normal, depth_ = g.depth;
            raw_ = b.create({"ao.raw", g.aoWidth, g.aoHeight, Format::R16F});
        },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(normal_), s_.pointSampler);
            c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth_), s_.pointSampler);
            if (screenBound_) {
                // Without the bound (depthLevels 0) the shader never reads these slots; the depth
                // stands in, so that every sampler the program declares is bound.
                const bool on = boundLevels_ > 0;
                c.ctx.setShaderResource(RTGI_TEX_AO_NEAREST, c.srv(on ? boundLevel0_ : depth_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_NEAREST_CHAIN, c.srv(on ? boundChain_ : depth_), s_.pointSampler);
            }
            beforeDraw(c.ctx);
            drawFullscreen(c, pipeline_, c.rtv(raw_), s_.view, constants_);
            afterDraw(c.ctx);
            if (screenBound_) {
                c.ctx.setShaderResource(RTGI_TEX_AO_NEAREST, {});
                c.ctx.setShaderResource(RTGI_TEX_AO_NEAREST_CHAIN, {});
            }
        });
    return raw_;
}

} // namespace rtgi::ao
