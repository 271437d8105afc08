#include "ao/CAORenderer.h"

#include <cmath>
#include <cstring>

#include "ao/FullscreenPass.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CMesh.h"

namespace rtgi::ao {
using namespace render;

namespace {

glm::vec4 sizeOf(std::uint32_t x, std::uint32_t y) { return {float(x), float(y), 1.0f / float(x), 1.0f / float(y)}; }

// The AO buffer's size: the G-buffer's, or half of it.
std::uint32_t aoSide(std::uint32_t side, bool half) { return half ? std::max(1u, side / 2) : side; }

// The blur's depth sharpness (blur.frag's blurDirection.z; the composite's BLUR_SHARPNESS).
constexpr float kBlurSharpness = 8.0f;

} // namespace

CAORenderer::CAORenderer(CRenderDevice& device, const CResourceManager& res)
    : device_(device), graph_(device), resources_(res) {
    for (int motion = 0; motion < 2; ++motion) {
        GBufferPrograms& g = gbuffer_[motion];
        const std::string defines = "#define MOTION " + std::to_string(motion) + "\n";
        const char* label = motion ? "gbuffer.motion" : "gbuffer";
        g.program = buildProgram(device, res, "gbuffer.vert", "gbuffer.frag", defines);
        g.pipeline = device.createPipeline({.program = g.program, .layout = staticMeshLayout(), .label = label});
        // MD2 models: keyframes interpolated in the vertex shader, instanced (CAnimatedMesh.h).
        g.md2Program = buildProgram(device, res, "gbuffer_md2.vert", "gbuffer.frag", defines);
        g.md2Pipeline = device.createPipeline({.program = g.md2Program, .layout = animatedMeshLayout(),
                                               .label = motion ? "gbuffer.md2.motion" : "gbuffer.md2"});
    }
    blurHProgram_ = buildFullscreenProgram(device, res, "blur.frag", "#define BLUR_HORIZONTAL 1\n");
    blurVProgram_ = buildFullscreenProgram(device, res, "blur.frag");
    for (int smooth = 0; smooth < 2; ++smooth) {
        upsamplePrograms_[smooth] =
            buildFullscreenProgram(device, res, "upsample.frag", "#define UPSAMPLE_SMOOTH " + std::to_string(smooth) + "\n");
        upsamplePipelines_[smooth] = device.createPipeline(fullscreenPipeline(upsamplePrograms_[smooth], "upsample"));
    }
    blurHPipeline_ = device.createPipeline(fullscreenPipeline(blurHProgram_, "blur.h"));
    blurVPipeline_ = device.createPipeline(fullscreenPipeline(blurVProgram_, "blur.v"));

    frameConstants_ = createConstantBuffer(device, sizeof(FrameConstants), "ao.frame");
    viewConstants_ = createConstantBuffer(device, sizeof(AOViewConstants), "ao.view");
    blurHConstants_ = createConstantBuffer(device, sizeof(BlurConstants), "ao.blurH");
    blurVConstants_ = createConstantBuffer(device, sizeof(BlurConstants), "ao.blurV");
    compositeConstants_ = createConstantBuffer(device, sizeof(CompositeConstants), "ao.composite");

    // 4x4 random unit vectors for the random reflection trick (fixed seed: repeatable).
    std::uint8_t noise[16 * 4];
    std::uint32_t state = 0x9E3779B9u;
    auto next = [&]() { state = state * 1664525u + 1013904223u; return float(state >> 8) / float(1u << 24); };
    for (int i = 0; i < 16; ++i) {
        glm::vec3 v;
        do v = glm::vec3(next(), next(), next()) * 2.0f - 1.0f;
        while (glm::dot(v, v) > 1.0f || glm::dot(v, v) < 1e-3f);
        v = glm::normalize(v) * 0.5f + 0.5f;
        // Vector i is texel (i % 4, i / 4) counted from the bottom row, as gl_FragCoord
        // tiles it; the data goes up top row first.
        const int at = ((3 - i / 4) * 4 + i % 4) * 4;
        noise[at + 0] = std::uint8_t(v.x * 255.0f + 0.5f);
        noise[at + 1] = std::uint8_t(v.y * 255.0f + 0.5f);
        noise[at + 2] = std::uint8_t(v.z * 255.0f + 0.5f);
        noise[at + 3] = 255;
    }
    noise_ = device.createTexture({.width = 4, .height = 4, .initialData = noise, .label = "ao.noise"});
    noiseView_ = device.createShaderResourceView({.texture = noise_});
    pointSampler_ = device.createSampler({.minFilter = Filter::Nearest, .magFilter = Filter::Nearest,
                                          .addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge,
                                          .label = "point"});
    linearSampler_ = device.createSampler({.addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge,
                                           .label = "linear"});
    const TechniqueServices services{device, res, noiseView_, pointSampler_, linearSampler_, viewConstants_};
    for (const TechniqueModule* m : techniqueModules()) techniques_.push_back(m->create(services));
    denoiser_ = std::make_unique<CAODenoiser>(services);
}

CAORenderer::~CAORenderer() {
    graph_.clear();
    techniques_.clear();
    sceneRays_.reset();
    denoiser_.reset();
    releaseReadbacks();
    for (auto& t : timers_)
        for (auto q : t.query) device_.destroyTimerQuery(q);
    for (auto b : {frameConstants_, viewConstants_, blurHConstants_, blurVConstants_, compositeConstants_})
        device_.destroyBuffer(b);
    device_.destroyShaderResourceView(noiseView_);
    device_.destroyTexture(noise_);
    device_.destroySampler(pointSampler_);
    device_.destroySampler(linearSampler_);
    for (const GBufferPrograms& g : gbuffer_) {
        for (auto p : {g.pipeline, g.md2Pipeline}) device_.destroyPipeline(p);
        for (auto p : {g.program, g.md2Program}) device_.destroyProgram(p);
    }
    for (auto p : {blurHPipeline_, blurVPipeline_, upsamplePipelines_[0], upsamplePipelines_[1]}) device_.destroyPipeline(p);
    for (auto p : {blurHProgram_, blurVProgram_, upsamplePrograms_[0], upsamplePrograms_[1]}) device_.destroyProgram(p);
    for (auto& [key, c] : composites_) {
        device_.destroyPipeline(c.pipeline);
        device_.destroyProgram(c.program);
    }
}

void CAORenderer::setSettings(const AOSettings& in) {
    AOSettings s = in.sanitised();
    if (s.needsRebuild(settings_)) dirty_ = true;
    settings_ = s;
}

void CAORenderer::setProbePass(ProbePass probe) {
    probe_ = std::move(probe);
    dirty_ = true;
}

void CAORenderer::setFusedPasses(bool fused) {
    if (fused != fused_) dirty_ = true;
    fused_ = fused;
}

TextureHandle CAORenderer::occlusionTexture() {
    if (r_.occlusion.valid()) return graph_.texture(r_.occlusion);
    if (!r_.compositeAO.valid() || !graph_.alive(r_.compositeAO)) return {};
    CRenderContext& ctx = device_.context();
    if (aoSource_ == AOSource::BlurPairs)   // the vertical blur the composite did in its own taps, as blur.v does it
        return runReadback(blurred_, "ao.blurred", r_.compositeAO, [&](RenderTargetViewHandle rtv) {
            ctx.setShaderResource(RTGI_TEX_BLUR_INPUT, graph_.srv(r_.compositeAO), pointSampler_);
            drawFullscreen(ctx, blurVPipeline_, rtv, viewConstants_, blurVConstants_);
            ctx.setShaderResource(RTGI_TEX_BLUR_INPUT, {});
        });
    if (aoSource_ == AOSource::Denoise)     // the last denoise level, as denoise.2 does it
        return runReadback(denoised_, "ao.denoised", r_.compositeAO, [&](RenderTargetViewHandle rtv) {
            denoiser_->drawLastLevel(ctx, graph_.srv(r_.compositeAO), graph_.srv(r_.depth), graph_.srv(r_.normal), rtv);
        });
    return {};
}

TextureHandle CAORenderer::bentNormalTexture() const {
    return r_.bent.valid() && graph_.alive(r_.bent) ? graph_.texture(r_.bent) : TextureHandle{};
}

TextureHandle CAORenderer::fullResolutionOcclusion() {
    if (!settings_.halfResolution || aoSource_ == AOSource::None) return occlusionTexture();
    if (r_.full.valid()) return graph_.texture(r_.full);
    const TextureHandle half = occlusionTexture();
    if (!half.valid() || !graph_.alive(r_.normal)) return {};
    CRenderContext& ctx = device_.context();
    return runReadback(upsampled_, "ao.upsampled", r_.depth, [&](RenderTargetViewHandle rtv) {
        ctx.setShaderResource(RTGI_TEX_UPSAMPLE_AO, graph_.srv(r_.occlusion), pointSampler_);
        ctx.setShaderResource(RTGI_TEX_UPSAMPLE_DEPTH, graph_.srv(r_.depth), pointSampler_);
        ctx.setShaderResource(RTGI_TEX_UPSAMPLE_NORMAL, graph_.srv(r_.normal), pointSampler_);
        drawFullscreen(ctx, upsamplePipelines_[upsampleSmooth()], rtv, viewConstants_);
        for (std::uint32_t slot : {RTGI_TEX_UPSAMPLE_AO, RTGI_TEX_UPSAMPLE_DEPTH, RTGI_TEX_UPSAMPLE_NORMAL})
            ctx.setShaderResource(slot, {});
    });
}

void CAORenderer::resetHistory() {
    denoiser_->resetHistory();
    motion_.forget();
    sequence_ = 0;
}

TextureHandle CAORenderer::runReadback(Readback& rb, const char* label, FGResource sizeOf,
                                       const std::function<void(RenderTargetViewHandle)>& draw) {
    const auto* size = device_.texture(graph_.texture(sizeOf));
    if (!size) return {};
    if (!rb.texture) {
        rb.texture = device_.createTexture({.width = size->width, .height = size->height, .format = Format::R16F,
                                            .bind = Bind::RenderTarget | Bind::ShaderResource, .label = label});
        rb.rtv = device_.createRenderTargetView({.texture = rb.texture});
    }
    if (rb.frame != frameIndex_) {
        draw(rb.rtv);
        rb.frame = frameIndex_;
    }
    return rb.texture;
}

void CAORenderer::releaseReadbacks() {
    for (Readback* rb : {&blurred_, &denoised_, &upsampled_}) {
        if (rb->rtv) device_.destroyRenderTargetView(rb->rtv);
        if (rb->texture) device_.destroyTexture(rb->texture);
        *rb = {};
    }
}

std::vector<FGAllocation> CAORenderer::allocations() const {
    std::vector<FGAllocation> a = graph_.allocations();
    const std::pair<const Readback*, const char*> readbacks[] = {
        {&blurred_, "ao.blurred"}, {&denoised_, "ao.denoised"}, {&upsampled_, "ao.upsampled"}};
    for (const auto& [rb, name] : readbacks)
        if (const auto* t = device_.texture(rb->texture))
            a.push_back({name, t->width, t->height, Format::R16F, std::size_t(t->width) * t->height * 2});
    for (FGAllocation& h : denoiser_->allocations()) a.push_back(std::move(h));
    return a;
}

CAORenderer::GBufferTextures CAORenderer::gbufferTextures() const {
    GBufferTextures g{graph_.texture(r_.normal), graph_.texture(r_.depth), graph_.texture(r_.albedo), {},
                      r_.motion.valid() ? graph_.texture(r_.motion) : TextureHandle{}};
    if (active_)
        if (auto extra = active_->intermediates(); !extra.empty()) g.coarse = graph_.texture(extra.front());
    return g;
}

void CAORenderer::addTimedPass(const std::string& name, std::function<void(FGBuilder&)> setup,
                               std::function<void(FGContext&)> execute) {
    timers_.push_back({name, {device_.createTimerQuery(), device_.createTimerQuery(), device_.createTimerQuery()}, {}});
    const std::size_t t = timers_.size() - 1;
    graph_.addPass(name, std::move(setup), [this, t, execute = std::move(execute)](FGContext& c) {
        Timer& timer = timers_[t];
        const std::size_t slot = frameIndex_ % 3;
        c.ctx.beginTimer(timer.query[slot]);
        execute(c);
        c.ctx.endTimer(timer.query[slot]);
        timer.pending[slot] = true;
    });
}

void CAORenderer::collectTimes() {
    // Results three frames old are certainly done; waiting costs nothing then.
    const std::size_t slot = (frameIndex_ + 1) % 3;
    std::vector<PassTime> out;
    for (auto& t : timers_) {
        if (!t.pending[slot]) continue;
        if (auto ms = device_.context().timerMilliseconds(t.query[slot], true)) out.push_back({t.pass, *ms});
        t.pending[slot] = false;
    }
    if (!out.empty()) times_ = std::move(out);
}

void CAORenderer::addGBufferPass(std::uint32_t w, std::uint32_t h) {
    const Format normalFormat = settings_.fp32 ? Format::RGBA32F : Format::RGBA16F;
    const bool writesMotion = settings_.temporalOn();
    addTimedPass("gbuffer",
        [&, writesMotion](FGBuilder& b) {
            r_.normal = b.create({"gbuffer.normal", w, h, normalFormat});
            r_.depth = b.create({"gbuffer.depth", w, h, Format::R32F});
            r_.albedo = b.create({"gbuffer.albedo", w, h, Format::RGBA8});
            r_.zbuffer = b.create({"gbuffer.zbuffer", w, h, Format::Depth32F});
            if (writesMotion) r_.motion = b.create({"gbuffer.motion", w, h, Format::RGBA16F});
        },
        [this](FGContext& c) {
            const Resources& r = r_;
            RenderPassDesc pass{.colors = {{.view = c.rtv(r.normal), .load = LoadAction::Clear, .clear = {0, 0, 0, 0}},
                                           {.view = c.rtv(r.depth), .load = LoadAction::Clear, .clear = {0, 0, 0, 0}},   // 0: no surface
                                           {.view = c.rtv(r.albedo), .load = LoadAction::Clear, .clear = {0, 0, 0, 0}}},
                                .depth = {.view = c.dsv(r.zbuffer), .load = LoadAction::Clear, .clearDepth = 1.0f}};
            MotionHistory* motion = r.motion.valid() ? &motion_ : nullptr;
            if (motion) pass.colors.push_back({.view = c.rtv(r.motion), .load = LoadAction::Clear, .clear = {0, 0, 1, 0}});
            const GBufferPrograms& g = gbuffer_[motion ? 1 : 0];
            c.ctx.beginRenderPass(pass);
            c.ctx.setPipeline(g.pipeline);
            c.ctx.setUniformBuffer(Slot::FrameBlock, frameConstants_);
            const Frustum frustum(clipFromWorld_);
            const DrawOptions options{.frustum = frustumCulling ? &frustum : nullptr, .order = drawOrder};
            auto items = scene_->collect(Pass::Geometry);
            scene_->draw(c.ctx, items, &view_, motion, options);
            auto animated = scene_->collectAnimated(Pass::Geometry);
            scene_->drawAnimated(c.ctx, animated, &view_, g.md2Pipeline, g.pipeline, motion, options);
            c.ctx.endRenderPass();
            if (motion) {
                motion->view = view_;
                motion->started = true;
            }
        });
}

// The separable blur: horizontal into blurH ((occlusion, depth) pairs), then, unless the
// composite does the vertical taps itself, vertical into blurV.
void CAORenderer::addBlurPasses(std::uint32_t aw, std::uint32_t ah, bool vertical) {
    addTimedPass("blur.h",
        [&, aw, ah](FGBuilder& b) { b.read(r_.raw); b.read(r_.depth); r_.blurH = b.create({"ao.blurH", aw, ah, Format::RG16F}); },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_BLUR_INPUT, c.srv(r_.raw), pointSampler_);
            c.ctx.setShaderResource(RTGI_TEX_BLUR_DEPTH, c.srv(r_.depth), pointSampler_);
            drawFullscreen(c, blurHPipeline_, c.rtv(r_.blurH), viewConstants_, blurHConstants_);
        });
    r_.occlusion = {};
    if (!vertical) return;
    addTimedPass("blur.v",
        [&, aw, ah](FGBuilder& b) { b.read(r_.blurH); r_.blurV = b.create({"ao.blurred", aw, ah, Format::R16F}); },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_BLUR_INPUT, c.srv(r_.blurH), pointSampler_);
            drawFullscreen(c, blurVPipeline_, c.rtv(r_.blurV), viewConstants_, blurVConstants_);
        });
    r_.occlusion = r_.blurV;
}

// The unfused graph's joint-bilateral upsample of the half-resolution AO into "ao.full".
void CAORenderer::addUpsamplePass(std::uint32_t w, std::uint32_t h) {
    addTimedPass("upsample",
        [&, w, h](FGBuilder& b) {
            b.read(r_.occlusion);
            b.read(r_.depth);
            b.read(r_.normal);
            r_.full = b.create({"ao.full", w, h, Format::R16F});
        },
        [this](FGContext& c) {
            c.ctx.setShaderResource(RTGI_TEX_UPSAMPLE_AO, c.srv(r_.occlusion), pointSampler_);
            c.ctx.setShaderResource(RTGI_TEX_UPSAMPLE_DEPTH, c.srv(r_.depth), pointSampler_);
            c.ctx.setShaderResource(RTGI_TEX_UPSAMPLE_NORMAL, c.srv(r_.normal), pointSampler_);
            drawFullscreen(c, upsamplePipelines_[upsampleSmooth()], c.rtv(r_.full), viewConstants_);
            for (std::uint32_t slot : {RTGI_TEX_UPSAMPLE_AO, RTGI_TEX_UPSAMPLE_DEPTH, RTGI_TEX_UPSAMPLE_NORMAL})
                c.ctx.setShaderResource(slot, {});
        });
}

bool CAORenderer::showsBent() const { return settings_.view == DebugView::BentNormals && r_.bent.valid(); }

int CAORenderer::upsampleSmooth() const {
    const AOSettings& s = settings_;
    return !s.blur && !s.denoiseOn() && !s.temporalOn() ? 1 : 0;
}

PipelineHandle CAORenderer::compositePipeline() {
    const AOSettings& s = settings_;
    const std::string key = "#define VIEW_MODE " + std::to_string(int(s.view)) + "\n#define AO_SOURCE " +
                            std::to_string(int(aoSource_)) + "\n#define LIGHT_COUNT " + std::to_string(compositeLights_) +
                            "\n#define AO_ON_ALL_LIGHT " + (s.aoOnAllLight ? "1" : "0") + "\n#define MULTI_BOUNCE " +
                            (s.multiBounce ? "1" : "0") + "\n#define BLUR_SHARPNESS " + std::to_string(kBlurSharpness) + "\n" +
                            (aoSource_ == AOSource::Denoise ? CAODenoiser::lastLevelDefines() : std::string()) +
                            "#define BENT_SOURCE " + (showsBent() ? "1" : "0") + "\n" +
                            (aoSource_ == AOSource::Upsample ? "#define UPSAMPLE_SMOOTH " + std::to_string(upsampleSmooth()) + "\n"
                                                             : std::string());
    auto it = composites_.find(key);
    if (it == composites_.end()) {
        const ProgramHandle p = buildFullscreenProgram(device_, resources_, "composite.frag", key);
        it = composites_.emplace(key, CompositeProgram{p, device_.createPipeline(fullscreenPipeline(p, "composite"))}).first;
    }
    return it->second.pipeline;
}

void CAORenderer::addCompositePass() {
    addTimedPass("composite",
        [&](FGBuilder& b) {
            b.read(r_.albedo);
            b.read(r_.normal);
            b.read(r_.depth);
            if (r_.compositeAO.valid()) b.read(r_.compositeAO);
            if (showsBent()) b.read(r_.bent);
            b.write(r_.out);
        },
        [this](FGContext& c) {
            const Resources& r = r_;
            c.ctx.setShaderResource(RTGI_TEX_COMPOSITE_ALBEDO, c.srv(r.albedo), pointSampler_);
            c.ctx.setShaderResource(RTGI_TEX_COMPOSITE_NORMAL, c.srv(r.normal), pointSampler_);
            c.ctx.setShaderResource(RTGI_TEX_COMPOSITE_DEPTH, c.srv(r.depth), pointSampler_);
            // The bent-normal view reads the bent normals where the AO would be.
            const FGResource ao = showsBent() ? r.bent : r.compositeAO;
            c.ctx.setShaderResource(RTGI_TEX_COMPOSITE_AO, ao.valid() ? c.srv(ao) : ShaderResourceViewHandle{}, pointSampler_);
            c.ctx.setUniformBuffer(kCompositeBlock, compositeConstants_);
            drawFullscreen(c, compositePipeline(), c.rtv(r.out), viewConstants_);
            for (std::uint32_t slot : {RTGI_TEX_COMPOSITE_ALBEDO, RTGI_TEX_COMPOSITE_NORMAL, RTGI_TEX_COMPOSITE_DEPTH, RTGI_TEX_COMPOSITE_AO})
                c.ctx.setShaderResource(slot, {});
        });
}

void CAORenderer::addProbePass(std::uint32_t aw, std::uint32_t ah) {
    if (!probe_) return;
    graph_.addPass("probe",
        [&](FGBuilder& b) {
            b.read(r_.normal);
            b.read(r_.depth);
            probeTarget_ = b.create({"bench.probe", aw, ah, Format::R16F});
        },
        [this](FGContext& c) { probe_(c, {r_.normal, r_.depth, probeTarget_, viewConstants_, noiseView_, pointSampler_}); });
    graph_.markOutput(probeTarget_);
}

void CAORenderer::build(std::uint32_t w, std::uint32_t h, const FrameTarget& frame) {
    graph_.clear();
    releaseReadbacks();
    for (auto& t : timers_)
        for (auto q : t.query) device_.destroyTimerQuery(q);
    timers_.clear();
    times_.clear();
    r_ = {};
    probeTarget_ = {};
    active_ = nullptr;
    activeModule_ = nullptr;
    aoSource_ = AOSource::None;
    const AOSettings& s = settings_;
    const std::uint32_t aw = aoSide(w, s.halfResolution), ah = aoSide(h, s.halfResolution);

    r_.out = graph_.importTarget("frame", frame.texture, frame.rtv, {}, w, h);
    addGBufferPass(w, h);
    if (const TechniqueInfo* t = findTechnique(s.method)) {
        const auto modules = techniqueModules();
        const std::size_t m = std::size_t(std::find(modules.begin(), modules.end(), &t->module) - modules.begin());
        active_ = techniques_.at(m).get();
        activeModule_ = &t->module;
        variant_ = t->variant;
        AddPass add = [this](const std::string& name, std::function<void(FGBuilder&)> setup,
                             std::function<void(FGContext&)> execute) { addTimedPass(name, std::move(setup), std::move(execute)); };
        r_.raw = r_.occlusion = active_->addPasses({s, variant_, r_.normal, r_.depth, w, h, aw, ah, add});
        r_.bent = active_->bentNormals();
        if (r_.bent.valid()) graph_.markOutput(r_.bent);
        addProbePass(aw, ah);
        // The composite does the vertical blur taps where the blur is the last stage at full
        // resolution (at half resolution it upsamples instead: taps of taps cost more).
        // Likewise the last denoise level.
        const bool fuseBlur = fused_ && s.blur && !s.halfResolution && !s.temporalOn() && !s.denoiseOn();
        const bool fuseDenoise = fused_ && s.denoiseOn() && !s.halfResolution;
        if (s.blur) addBlurPasses(aw, ah, !fuseBlur);
        const DenoiseInputs in{r_.normal, r_.depth, r_.motion};
        if (s.temporalOn()) r_.occlusion = denoiser_->addTemporalPass(add, r_.occlusion, in, aw, ah);
        if (s.denoiseOn()) r_.occlusion = denoiser_->addSpatialPasses(add, r_.occlusion, in, aw, ah, fuseDenoise);
        if (fuseBlur) {
            aoSource_ = AOSource::BlurPairs;
            r_.compositeAO = r_.blurH;
        } else if (fuseDenoise) {
            aoSource_ = AOSource::Denoise;
            r_.compositeAO = r_.occlusion;
            r_.occlusion = {};
        } else if (s.halfResolution && fused_) {
            aoSource_ = AOSource::Upsample;
            r_.compositeAO = r_.occlusion;
        } else {
            if (s.halfResolution) addUpsamplePass(w, h);
            aoSource_ = AOSource::Buffer;
            r_.compositeAO = s.halfResolution ? r_.full : r_.occlusion;
        }
    } else {
        addProbePass(aw, ah);
    }
    if (!s.temporalOn()) denoiser_->releaseHistory();
    resetHistory();
    addCompositePass();
    graph_.markOutput(r_.out);
    graph_.compile();
    builtWidth_ = w;
    builtHeight_ = h;
    builtFrame_ = frame;
    dirty_ = false;
}

void CAORenderer::updateComposite(CRenderContext& ctx, CBasicSceneManager& scene) {
    CompositeConstants cc;
    const auto& lights = scene.lights();
    const int n = std::min<int>(int(lights.size()), kMaxLights);
    cc.lightCount = {n, 0, 0, 0};
    compositeLights_ = n;
    for (int i = 0; i < n; ++i) {
        const auto& l = lights[std::size_t(i)];
        const glm::dvec4 p = view_ * glm::dvec4(glm::dvec3(l.position), 1.0);
        cc.lightPositionRange[i] = glm::vec4(glm::vec3(p), l.range);
        cc.lightColor[i] = glm::vec4(l.color * l.intensity, 1.0f);
    }
    cc.ambient = glm::vec4(scene.ambient, scene.ambientStrength);
    cc.flags = {aoSource_ != AOSource::None ? 1 : 0, settings_.aoOnAllLight ? 1 : 0, int(settings_.view),
                settings_.multiBounce ? 1 : 0};
    cc.background = {background.r, background.g, background.b, background.a};
    ctx.updateBuffer(compositeConstants_, &cc, sizeof cc);
}

void CAORenderer::render(CRenderContext& ctx, CBasicSceneManager& scene, const CCamera& camera, const CViewport& viewport,
                         const FrameTarget& frame, double sceneTime) {
    const std::uint32_t w = std::max(1u, viewport.width), h = std::max(1u, viewport.height);
    if (dirty_ || w != builtWidth_ || h != builtHeight_ || !(frame.texture == builtFrame_.texture) ||
        !(frame.rtv == builtFrame_.rtv))
        build(w, h, frame);
    const AOSettings& s = settings_;
    scene_ = &scene;
    view_ = camera.viewDouble();

    FrameConstants f = scene.frameConstants(camera, viewport, sceneTime);
    if (motion_.started) f.previousProjection = previousProjection_;
    ctx.updateBuffer(frameConstants_, &f, sizeof f);
    denoiser_->update(ctx, view_, motion_.started ? motion_.view : view_);
    previousProjection_ = f.projection;
    clipFromWorld_ = glm::dmat4(f.projection) * view_;

    const glm::mat4 proj = f.projection;
    AOViewConstants v;
    v.projection = proj;
    v.projectionScale = {proj[0][0], proj[1][1], camera.mode() == CCamera::Mode::Ortho ? 1.0f : 0.0f, 0.0f};
    v.gbufferSize = sizeOf(w, h);
    v.targetSize = sizeOf(aoSide(w, s.halfResolution), aoSide(h, s.halfResolution));
    ctx.updateBuffer(viewConstants_, &v, sizeof v);
    if (activeModule_ && activeModule_->tracesScene) {
        if (!sceneRays_) sceneRays_ = std::make_unique<CSceneRays>(device_);
        sceneRays_->waitForBuild = waitForSceneBuild;
        sceneRays_->update(ctx, scene, view_, sceneTime);
    } else {
        sceneRays_.reset();
    }
    if (active_) active_->update(ctx, {s, variant_, v, sequence_, s.temporalOn(), sceneRays_.get()});
    const BlurConstants blurH{{1, 0, kBlurSharpness, 0}}, blurV{{0, 1, kBlurSharpness, 0}};
    ctx.updateBuffer(blurHConstants_, &blurH, sizeof blurH);
    ctx.updateBuffer(blurVConstants_, &blurV, sizeof blurV);
    updateComposite(ctx, scene);

    graph_.execute(ctx);
    collectTimes();
    ++frameIndex_;
    ++sequence_;
}

} // namespace rtgi::ao
