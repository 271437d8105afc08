#include "ao/CAODenoiser.h"

#include "ao/FullscreenPass.h"
#include "core/Error.h"

namespace rtgi::ao {
using namespace render;

namespace {

// C++ mirror of temporal.frag's Temporal block (std140).
struct TemporalConstants {
    glm::mat4 currentToPreviousView{1.0f};
    glm::vec4 temporal{0.0f};   // x = history valid, y = frame cap, z = depth tolerance, w = normal threshold
};

// C++ mirror of denoise.frag's Denoise block (std140).
struct DenoiseConstants {
    glm::vec4 step{1.0f, 1.0f, 0.0f, 0.0f};   // x = tap spacing, y = plane tolerance in footprints
};

// The à-trous levels: a 3x3 kernel at tap spacing 1 and 2, a 7x7 reach in two passes.
// On llvmpipe a 5x5 kernel (9x9 reach) cost 2-3x as much for the same noise on a flat
// floor and flattened crease gradients more; a level at spacing 4 flattens them further
// (tests/ao/temporal_test.cpp measures both).
constexpr int kLevels = kDenoiseLevels;
constexpr int kSteps[kLevels] = {1, 2};
constexpr const char* kSpatialPass[kLevels] = {"denoise.1", "denoise.2"};
constexpr const char* kSpatialTarget[kLevels] = {"ao.denoise1", "ao.denoised"};

// A surface's depth may change this much (relative) between frames beyond what its motion
// says before its history counts as another surface's: fp16 motion and 8-bit normals
// leave ~0.1%; a pillar's edge against a far wall differs by far more.
constexpr float kDepthTolerance = 0.03f;
// The history's normal must agree to within about 25 degrees.
constexpr float kNormalThreshold = 0.9f;
// A tap next to the centre keeps weight exp(-1) at this many centre footprints off the
// centre's plane (denoise.frag lets it grow with the tap's distance).
constexpr float kPlaneTolerance = 1.0f;

} // namespace

CAODenoiser::CAODenoiser(const TechniqueServices& s) : s_(s) {
    temporalProgram_ = buildFullscreenProgram(s.device, s.resources, "temporal.frag");
    denoiseProgram_ = buildFullscreenProgram(s.device, s.resources, "denoise.frag");
    temporalPipeline_ = s.device.createPipeline(fullscreenPipeline(temporalProgram_, "temporal"));
    denoisePipeline_ = s.device.createPipeline(fullscreenPipeline(denoiseProgram_, "denoise"));
    temporalConstants_ = createConstantBuffer(s.device, sizeof(TemporalConstants), "ao.temporal");
    for (int i = 0; i < kLevels; ++i) denoiseConstants_[i] = createConstantBuffer(s.device, sizeof(DenoiseConstants), kSpatialPass[i]);
}

CAODenoiser::~CAODenoiser() {
    releaseHistory();
    s_.device.destroyBuffer(temporalConstants_);
    for (auto b : denoiseConstants_) s_.device.destroyBuffer(b);
    for (auto p : {temporalPipeline_, denoisePipeline_}) s_.device.destroyPipeline(p);
    for (auto p : {temporalProgram_, denoiseProgram_}) s_.device.destroyProgram(p);
}

void CAODenoiser::releaseHistory() {
    for (History& h : history_) {
        if (h.srv) s_.device.destroyShaderResourceView(h.srv);
        if (h.rtv) s_.device.destroyRenderTargetView(h.rtv);
        if (h.texture) s_.device.destroyTexture(h.texture);
        h = {};
    }
    historyWidth_ = historyHeight_ = 0;
    resetHistory();
}

void CAODenoiser::resetHistory() {
    historyFrames_ = 0;
    current_ = 0;
}

std::vector<FGAllocation> CAODenoiser::allocations() const {
    std::vector<FGAllocation> out;
    for (int i = 0; i < 2; ++i)
        if (history_[i].texture)
            out.push_back({"ao.history" + std::to_string(i), historyWidth_, historyHeight_, Format::RGBA32F,
                           std::size_t(historyWidth_) * historyHeight_ * 16});
    return out;
}

TextureHandle CAODenoiser::historyTexture() const { return history_[current_ ^ 1].texture; }

FGResource CAODenoiser::addTemporalPass(const AddPass& add, FGResource occlusion, const DenoiseInputs& in,
                                        std::uint32_t aw, std::uint32_t ah) {
    if (aw != historyWidth_ || ah != historyHeight_ || !history_[0].texture) {
        releaseHistory();
        for (int i = 0; i < 2; ++i) {
            History& h = history_[i];
            const std::string label = "ao.history" + std::to_string(i);
            h.texture = s_.device.createTexture({.width = aw, .height = ah, .format = Format::RGBA32F,
                                                 .bind = Bind::RenderTarget | Bind::ShaderResource, .label = label});
            if (!h.texture) throw Error(label, "the device could not create the AO history (" + std::to_string(aw) + "x" +
                                                   std::to_string(ah) + " RGBA32F)");
            h.rtv = s_.device.createRenderTargetView({.texture = h.texture});
            h.srv = s_.device.createShaderResourceView({.texture = h.texture});
        }
        historyWidth_ = aw;
        historyHeight_ = ah;
    }
    resetHistory();
    add("temporal",
        [&, occlusion](FGBuilder& b) {
            in_ = occlusion, normal_ = in.normal, depth_ = in.depth, motion_ = in.motion;
            for (FGResource r : {in_, normal_, depth_, motion_}) b.read(r);
            out_ = b.create({"ao.temporal", aw, ah, Format::R16F});
        },
        [this](FGContext& c) {
            const History& write = history_[current_];
            const History& read = history_[current_ ^ 1];
            c.ctx.setShaderResource(RTGI_TEX_TEMPORAL_AO, c.srv(in_), s_.pointSampler);
            c.ctx.setShaderResource(RTGI_TEX_TEMPORAL_DEPTH, c.srv(depth_), s_.pointSampler);
            c.ctx.setShaderResource(RTGI_TEX_TEMPORAL_NORMAL, c.srv(normal_), s_.pointSampler);
            c.ctx.setShaderResource(RTGI_TEX_TEMPORAL_MOTION, c.srv(motion_), s_.pointSampler);
            c.ctx.setShaderResource(RTGI_TEX_TEMPORAL_HISTORY, read.srv, s_.pointSampler);
            c.ctx.beginRenderPass({.colors = {{.view = write.rtv}, {.view = c.rtv(out_)}}});
            c.ctx.setPipeline(temporalPipeline_);
            c.ctx.setUniformBuffer(kViewBlock, s_.view);
            c.ctx.setUniformBuffer(kPassBlock, temporalConstants_);
            c.ctx.draw(3);
            c.ctx.endRenderPass();
            // Nothing stays bound: the next frame renders into the history and the motion target.
            for (std::uint32_t slot : {RTGI_TEX_TEMPORAL_AO, RTGI_TEX_TEMPORAL_DEPTH, RTGI_TEX_TEMPORAL_NORMAL,
                                       RTGI_TEX_TEMPORAL_MOTION, RTGI_TEX_TEMPORAL_HISTORY})
                c.ctx.setShaderResource(slot, {});
            current_ ^= 1;
            ++historyFrames_;
        });
    return out_;
}

FGResource CAODenoiser::addSpatialPasses(const AddPass& add, FGResource occlusion, const DenoiseInputs& in,
                                         std::uint32_t aw, std::uint32_t ah, bool lastInComposite) {
    spatial_[0] = occlusion;
    normal_ = in.normal;
    depth_ = in.depth;
    const int passes = lastInComposite ? kLevels - 1 : kLevels;
    for (int i = 0; i < passes; ++i)
        add(kSpatialPass[i],
            [&, i](FGBuilder& b) {
                for (FGResource r : {spatial_[i], normal_, depth_}) b.read(r);
                spatial_[i + 1] = b.create({kSpatialTarget[i], aw, ah, Format::R16F});
            },
            [this, i](FGContext& c) {
                c.ctx.setShaderResource(RTGI_TEX_DENOISE_INPUT, c.srv(spatial_[i]), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_DENOISE_DEPTH, c.srv(depth_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_DENOISE_NORMAL, c.srv(normal_), s_.pointSampler);
                drawFullscreen(c, denoisePipeline_, c.rtv(spatial_[i + 1]), s_.view, denoiseConstants_[i]);
            });
    return spatial_[passes];
}

std::string CAODenoiser::lastLevelDefines() {
    return "#define DENOISE_STEP " + std::to_string(kSteps[kLevels - 1]) + "\n#define DENOISE_TOLERANCE " +
           std::to_string(kPlaneTolerance) + "\n";
}

void CAODenoiser::drawLastLevel(CRenderContext& ctx, ShaderResourceViewHandle input, ShaderResourceViewHandle depth,
                                ShaderResourceViewHandle normal, RenderTargetViewHandle target) {
    ctx.setShaderResource(RTGI_TEX_DENOISE_INPUT, input, s_.pointSampler);
    ctx.setShaderResource(RTGI_TEX_DENOISE_DEPTH, depth, s_.pointSampler);
    ctx.setShaderResource(RTGI_TEX_DENOISE_NORMAL, normal, s_.pointSampler);
    drawFullscreen(ctx, denoisePipeline_, target, s_.view, denoiseConstants_[kLevels - 1]);
    for (std::uint32_t slot : {RTGI_TEX_DENOISE_INPUT, RTGI_TEX_DENOISE_DEPTH, RTGI_TEX_DENOISE_NORMAL})
        ctx.setShaderResource(slot, {});
}

void CAODenoiser::update(CRenderContext& ctx, const glm::dmat4& view, const glm::dmat4& previousView) {
    TemporalConstants t;
    // Normals are view-space: the rotation from this view into the last one.
    t.currentToPreviousView = glm::mat4(previousView * glm::inverse(view));   // the shader takes its 3x3
    t.temporal = {historyFrames_ > 0 ? 1.0f : 0.0f, float(kTemporalFrameCap), kDepthTolerance, kNormalThreshold};
    ctx.updateBuffer(temporalConstants_, &t, sizeof t);
    for (int i = 0; i < kLevels; ++i) {
        const DenoiseConstants d{{float(kSteps[i]), kPlaneTolerance, 0.0f, 0.0f}};
        ctx.updateBuffer(denoiseConstants_[i], &d, sizeof d);
    }
}

} // namespace rtgi::ao
