#include "ao/CAORenderer.h"

#include <cmath>
#include <cstring>

#include "core/Error.h"
#include "render/CShaderSource.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CMesh.h"

namespace rtgi::ao {
using namespace render;

namespace {

// Slots of the AO passes, beyond the scene's (SceneConstants.h).
constexpr std::uint32_t kAOBlock = kAOParamsSlot, kCompositeBlock = 3;

float halton(std::uint32_t index, std::uint32_t base) {
    float f = 1.0f, r = 0.0f;
    for (; index > 0; index /= base) {
        f /= float(base);
        r += f * float(index % base);
    }
    return r;
}

// SSAO sample points in the unit ball: a Halton sequence, so any prefix of n samples is
// well spread (n = 8 and n = 256 read the same kernel). Radii 0.1..1 weighted towards
// the centre put more samples where occlusion is strongest (inside and on the sphere,
// thesis 3.1.4); every eighth sample lies on the sphere itself.
void fillKernel(glm::vec4 (&kernel)[256]) {
    for (std::uint32_t i = 0; i < 256; ++i) {
        const float z = 1.0f - 2.0f * halton(i + 1, 2), phi = 6.2831853f * halton(i + 1, 3);
        const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        float r = i % 8 == 7 ? 1.0f : 0.1f + 0.9f * halton(i + 1, 5) * halton(i + 1, 5);
        kernel[i] = glm::vec4(s * std::cos(phi) * r, s * std::sin(phi) * r, z * r, 0.0f);
    }
}

ProgramHandle buildProgram(CRenderDevice& device, const CResourceManager& res, const char* vs, const char* fs,
                           std::initializer_list<const char*> textures) {
    ProgramDesc d = loadProgramSources(res, vs, fs);
    d.uniformBlocks[0] = {"Frame", Slot::FrameBlock};
    d.uniformBlocks[1] = {"Object", Slot::ObjectBlock};
    d.uniformBlocks[2] = {"AOParams", kAOBlock};
    d.uniformBlocks[3] = {"Composite", kCompositeBlock};
    std::uint32_t slot = 0;
    for (const char* t : textures) d.textures[slot] = {t, slot}, ++slot;
    ProgramHandle p = device.createProgram(d);
    if (!p) throw Error(std::string(vs) + " + " + fs, "shader program failed to build (see the log)");
    return p;
}

PipelineDesc fullscreenPipeline(ProgramHandle p, const char* label) {
    PipelineDesc d{.program = p, .label = label};
    d.raster.cull = CullMode::None;
    d.depth.test = Toggle::Off;
    d.depth.write = Toggle::Off;
    return d;
}

} // namespace

CAORenderer::CAORenderer(CRenderDevice& device, const CResourceManager& res) : device_(device), graph_(device) {
    gbufferProgram_ = buildProgram(device, res, "gbuffer.vert", "gbuffer.frag", {"diffuseMap"});
    ssaoProgram_ = buildProgram(device, res, "fullscreen.vert", "ssao.frag", {"normalMap", "depthMap", "noiseMap"});
    haaoProgram_ = buildProgram(device, res, "fullscreen.vert", "haao.frag", {"normalMap", "depthMap", "noiseMap", "coarseMap"});
    downsampleProgram_ = buildProgram(device, res, "fullscreen.vert", "downsample.frag", {"normalMap", "depthMap"});
    blurProgram_ = buildProgram(device, res, "fullscreen.vert", "blur.frag", {"aoMap", "depthMap"});
    compositeProgram_ = buildProgram(device, res, "fullscreen.vert", "composite.frag",
                                     {"albedoMap", "normalMap", "depthMap", "aoMap"});
    gbufferPipeline_ = device.createPipeline({.program = gbufferProgram_, .layout = staticMeshLayout(), .label = "gbuffer"});
    // MD2 models: keyframes interpolated in the vertex shader, instanced (CAnimatedMesh.h).
    gbufferMd2Program_ = buildProgram(device, res, "gbuffer_md2.vert", "gbuffer.frag",
                                      {kMd2TextureNames[0], kMd2TextureNames[1], kMd2TextureNames[2], kMd2TextureNames[3]});
    gbufferMd2Pipeline_ = device.createPipeline({.program = gbufferMd2Program_, .layout = animatedMeshLayout(), .label = "gbuffer.md2"});
    ssaoPipeline_ = device.createPipeline(fullscreenPipeline(ssaoProgram_, "ssao"));
    haaoPipeline_ = device.createPipeline(fullscreenPipeline(haaoProgram_, "haao"));
    downsamplePipeline_ = device.createPipeline(fullscreenPipeline(downsampleProgram_, "downsample"));
    blurPipeline_ = device.createPipeline(fullscreenPipeline(blurProgram_, "blur"));
    compositePipeline_ = device.createPipeline(fullscreenPipeline(compositeProgram_, "composite"));

    auto ubo = [&](std::size_t size, const char* label) {
        return device.createBuffer({.size = size, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .label = label});
    };
    frameConstants_ = ubo(sizeof(FrameConstants), "ao.frame");
    aoConstants_ = ubo(sizeof(AOConstants), "ao.params");
    coarseConstants_ = ubo(sizeof(AOConstants), "ao.params.coarse");
    blurHConstants_ = ubo(sizeof(AOConstants), "ao.params.blurH");
    blurVConstants_ = ubo(sizeof(AOConstants), "ao.params.blurV");
    compositeConstants_ = ubo(sizeof(CompositeConstants), "ao.composite");

    // 4x4 random unit vectors for the random reflection trick (fixed seed: repeatable).
    std::uint8_t noise[16 * 4];
    std::uint32_t state = 0x9E3779B9u;
    auto next = [&]() { state = state * 1664525u + 1013904223u; return float(state >> 8) / float(1u << 24); };
    for (int i = 0; i < 16; ++i) {
        glm::vec3 v;
        do v = glm::vec3(next(), next(), next()) * 2.0f - 1.0f;
        while (glm::dot(v, v) > 1.0f || glm::dot(v, v) < 1e-3f);
        v = glm::normalize(v) * 0.5f + 0.5f;
        noise[i * 4 + 0] = std::uint8_t(v.x * 255.0f + 0.5f);
        noise[i * 4 + 1] = std::uint8_t(v.y * 255.0f + 0.5f);
        noise[i * 4 + 2] = std::uint8_t(v.z * 255.0f + 0.5f);
        noise[i * 4 + 3] = 255;
    }
    noise_ = device.createTexture({.width = 4, .height = 4, .initialData = noise, .label = "ao.noise"});
    noiseView_ = device.createShaderResourceView({.texture = noise_});
    pointSampler_ = device.createSampler({.minFilter = Filter::Nearest, .magFilter = Filter::Nearest,
                                          .addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge,
                                          .label = "point"});
    linearSampler_ = device.createSampler({.addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge,
                                           .label = "linear"});
    fillKernel(aoData_.kernel);
}

CAORenderer::~CAORenderer() {
    graph_.clear();
    for (auto& t : timers_)
        for (auto q : t.query) device_.destroyTimerQuery(q);
    for (auto b : {frameConstants_, aoConstants_, coarseConstants_, blurHConstants_, blurVConstants_, compositeConstants_})
        device_.destroyBuffer(b);
    device_.destroyShaderResourceView(noiseView_);
    device_.destroyTexture(noise_);
    device_.destroySampler(pointSampler_);
    device_.destroySampler(linearSampler_);
    for (auto p : {gbufferPipeline_, gbufferMd2Pipeline_, ssaoPipeline_, haaoPipeline_, downsamplePipeline_, blurPipeline_, compositePipeline_})
        device_.destroyPipeline(p);
    for (auto p : {gbufferProgram_, gbufferMd2Program_, ssaoProgram_, haaoProgram_, downsampleProgram_, blurProgram_, compositeProgram_})
        device_.destroyProgram(p);
}

void CAORenderer::setSettings(const AOSettings& in) {
    AOSettings s = in.sanitised();
    if (s.needsRebuild(settings_)) dirty_ = true;
    settings_ = s;
}

TextureHandle CAORenderer::occlusionTexture() const { return graph_.texture(r_.occlusion); }

CAORenderer::GBufferTextures CAORenderer::gbufferTextures() const {
    return {graph_.texture(r_.normal), graph_.texture(r_.depth), graph_.texture(r_.albedo), graph_.texture(r_.coarse)};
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

void CAORenderer::fullscreen(FGContext& c, PipelineHandle pipeline, BufferHandle constants, RenderTargetViewHandle target) {
    c.ctx.setRenderTargets({target});
    c.ctx.setViewport({});
    c.ctx.setPipeline(pipeline);
    c.ctx.setUniformBuffer(kAOBlock, constants);
    c.ctx.draw(3);
}

void CAORenderer::build(std::uint32_t w, std::uint32_t h, const FrameTarget& frame) {
    graph_.clear();
    for (auto& t : timers_)
        for (auto q : t.query) device_.destroyTimerQuery(q);
    timers_.clear();
    times_.clear();
    r_ = {};
    const AOSettings s = settings_;
    const Format normalFormat = s.fp32 ? Format::RGBA32F : Format::RGBA16F;
    const std::uint32_t aw = s.halfResolution ? std::max(1u, w / 2) : w, ah = s.halfResolution ? std::max(1u, h / 2) : h;

    r_.out = graph_.importTarget("frame", frame.texture, frame.rtv, {}, w, h);
    addTimedPass("gbuffer",
        [&](FGBuilder& b) {
            r_.normal = b.create({"gbuffer.normal", w, h, normalFormat});
            r_.depth = b.create({"gbuffer.depth", w, h, Format::R32F});
            r_.albedo = b.create({"gbuffer.albedo", w, h, Format::RGBA8});
            r_.zbuffer = b.create({"gbuffer.zbuffer", w, h, Format::Depth32F});
        },
        [this](FGContext& c) {
            const Resources& r = r_;
            c.ctx.setRenderTargets({c.rtv(r.normal), c.rtv(r.depth), c.rtv(r.albedo)}, c.dsv(r.zbuffer));
            c.ctx.setViewport({});
            c.ctx.clearRenderTarget(c.rtv(r.normal), {0, 0, 0, 0});
            c.ctx.clearRenderTarget(c.rtv(r.depth), {0, 0, 0, 0});   // 0: no surface
            c.ctx.clearRenderTarget(c.rtv(r.albedo), {0, 0, 0, 0});
            c.ctx.clearDepthStencil(c.dsv(r.zbuffer), 1.0f);
            c.ctx.setPipeline(gbufferPipeline_);
            c.ctx.setUniformBuffer(Slot::FrameBlock, frameConstants_);
            auto items = scene_->collect(Pass::Geometry);
            scene_->draw(c.ctx, items, &view_);
            auto animated = scene_->collectAnimated(Pass::Geometry);
            scene_->drawAnimated(c.ctx, animated, &view_, gbufferMd2Pipeline_, gbufferPipeline_);
        });

    const bool haao = s.method == AOMethod::HAAONear || s.method == AOMethod::HAAOFar || s.method == AOMethod::HAAOCombined;
    const bool far = s.method == AOMethod::HAAOFar || s.method == AOMethod::HAAOCombined;
    if (far) {
        const auto f = std::uint32_t(s.coarseFactor);
        const std::uint32_t cw = std::max(1u, (w + f - 1) / f), ch = std::max(1u, (h + f - 1) / f);
        addTimedPass("haao.coarse",
            [&](FGBuilder& b) { b.read(r_.normal); b.read(r_.depth); r_.coarse = b.create({"haao.coarse", cw, ch, Format::RGBA32F}); },
            [this](FGContext& c) {
                const Resources& r = r_;
                c.ctx.setShaderResource(0, c.srv(r.normal), pointSampler_);
                c.ctx.setShaderResource(1, c.srv(r.depth), pointSampler_);
                fullscreen(c, downsamplePipeline_, coarseConstants_, c.rtv(r.coarse));
            });
    }
    if (s.method == AOMethod::SSAO || haao) {
        const char* name = s.method == AOMethod::SSAO ? "ssao" : "haao";
        addTimedPass(name,
            [&](FGBuilder& b) {
                b.read(r_.normal);
                b.read(r_.depth);
                if (far) b.read(r_.coarse);
                r_.raw = r_.occlusion = b.create({"ao.raw", aw, ah, Format::R16F});
            },
            [this, far, haao](FGContext& c) {
                const Resources& r = r_;
                c.ctx.setShaderResource(0, c.srv(r.normal), pointSampler_);
                c.ctx.setShaderResource(1, c.srv(r.depth), pointSampler_);
                c.ctx.setShaderResource(2, noiseView_, pointSampler_);
                c.ctx.setShaderResource(3, far ? c.srv(r.coarse) : ShaderResourceViewHandle{}, pointSampler_);
                fullscreen(c, haao ? haaoPipeline_ : ssaoPipeline_, aoConstants_, c.rtv(r.raw));
                c.ctx.setShaderResource(3, {});
            });
        if (s.blur) {
            // The separable blur: horizontal into blurH, then vertical into blurV.
            auto blurPass = [&](const char* pass, const char* label, FGResource Resources::*in,
                                FGResource Resources::*out, BufferHandle constants) {
                addTimedPass(pass,
                    [&, label, in, out](FGBuilder& b) { b.read(r_.*in); b.read(r_.depth); r_.*out = b.create({label, aw, ah, Format::R16F}); },
                    [this, in, out, constants](FGContext& c) {
                        c.ctx.setShaderResource(0, c.srv(r_.*in), pointSampler_);
                        c.ctx.setShaderResource(1, c.srv(r_.depth), pointSampler_);
                        fullscreen(c, blurPipeline_, constants, c.rtv(r_.*out));
                    });
            };
            blurPass("blur.h", "ao.blurH", &Resources::raw, &Resources::blurH, blurHConstants_);
            blurPass("blur.v", "ao.blurred", &Resources::blurH, &Resources::blurV, blurVConstants_);
            r_.occlusion = r_.blurV;
        }
    }
    addTimedPass("composite",
        [&](FGBuilder& b) {
            b.read(r_.albedo);
            b.read(r_.normal);
            b.read(r_.depth);
            if (r_.occlusion.valid()) b.read(r_.occlusion);
            b.write(r_.out);
        },
        [this](FGContext& c) {
            const Resources& r = r_;
            c.ctx.setShaderResource(0, c.srv(r.albedo), pointSampler_);
            c.ctx.setShaderResource(1, c.srv(r.normal), pointSampler_);
            c.ctx.setShaderResource(2, c.srv(r.depth), pointSampler_);
            c.ctx.setShaderResource(3, r.occlusion.valid() ? c.srv(r.occlusion) : ShaderResourceViewHandle{}, linearSampler_);
            c.ctx.setUniformBuffer(kCompositeBlock, compositeConstants_);
            fullscreen(c, compositePipeline_, aoConstants_, c.rtv(r.out));
            for (std::uint32_t i = 0; i < 4; ++i) c.ctx.setShaderResource(i, {});
        });
    graph_.markOutput(r_.out);
    graph_.compile();
    builtWidth_ = w;
    builtHeight_ = h;
    builtFrame_ = frame;
    dirty_ = false;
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
    ctx.updateBuffer(frameConstants_, &f, sizeof f);

    const glm::mat4 proj = f.projection;
    const std::uint32_t aw = s.halfResolution ? std::max(1u, w / 2) : w, ah = s.halfResolution ? std::max(1u, h / 2) : h;
    auto size = [](std::uint32_t x, std::uint32_t y) { return glm::vec4(float(x), float(y), 1.0f / float(x), 1.0f / float(y)); };
    AOConstants& a = aoData_;
    a.projection = proj;
    a.projectionScale = {proj[0][0], proj[1][1], camera.mode() == CCamera::Mode::Ortho ? 1.0f : 0.0f, 0.0f};
    a.gbufferSize = size(w, h);
    a.targetSize = size(aw, ah);
    a.params0 = {s.radius, s.falloff, s.strength, s.bias};
    a.params1 = {s.epsilon, float(s.coarseFactor), 64.0f, 0.0f};
    const int mode = s.method == AOMethod::HAAOFar ? 1 : s.method == AOMethod::HAAOCombined ? 2 : 0;
    a.iparams = {s.samples, s.neighbourhood == Neighbourhood::Random ? 1 : 0, mode, int(frameIndex_ & 0x7fffffff)};
    a.blurDirection = {0, 0, 8.0f, 0};
    ctx.updateBuffer(aoConstants_, &a, sizeof a);
    // The other passes read only the header; upload just that much of their copies.
    const std::size_t header = offsetof(AOConstants, kernel);
    AOConstants b = a;
    const auto f2 = std::uint32_t(s.coarseFactor);
    b.targetSize = size(std::max(1u, (w + f2 - 1) / f2), std::max(1u, (h + f2 - 1) / f2));
    ctx.updateBuffer(coarseConstants_, &b, header);
    b = a;
    b.blurDirection = {1, 0, 8.0f, 0};
    ctx.updateBuffer(blurHConstants_, &b, header);
    b.blurDirection = {0, 1, 8.0f, 0};
    ctx.updateBuffer(blurVConstants_, &b, header);

    CompositeConstants cc;
    const auto& lights = scene.lights();
    const int n = std::min<int>(int(lights.size()), kMaxLights);
    cc.lightCount = {n, 0, 0, 0};
    for (int i = 0; i < n; ++i) {
        const auto& l = lights[std::size_t(i)];
        const glm::dvec4 p = view_ * glm::dvec4(glm::dvec3(l.position), 1.0);
        cc.lightPositionRange[i] = glm::vec4(glm::vec3(p), l.range);
        cc.lightColor[i] = glm::vec4(l.color * l.intensity, 1.0f);
    }
    cc.ambient = glm::vec4(scene.ambient, scene.ambientStrength);
    cc.flags = {occlusionTexture().valid() ? 1 : 0, s.aoOnAllLight ? 1 : 0, int(s.view), 0};
    cc.background = {background.r, background.g, background.b, background.a};
    ctx.updateBuffer(compositeConstants_, &cc, sizeof cc);

    graph_.execute(ctx);
    collectTimes();
    ++frameIndex_;
}

} // namespace rtgi::ao
