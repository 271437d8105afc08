#include "ao/techniques/HAAOTechnique.h"

#include <algorithm>

#include "ao/FullscreenPass.h"
#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {
using namespace render;

namespace {

constexpr float kEpsilonGrid[] = {0.0025f, 0.005f, 0.01f, 0.02f, 0.05f, 0.1f};
constexpr float kEpsilonQuickGrid[] = {0.05f};
constexpr std::uint8_t kNear = 1u << 0, kFar = 1u << 1, kBoth = 1u << 2;

constexpr ParameterSpec kParameters[] = {
    {.key = "epsilon", .help = "HAAO far: smallest occlusion that counts (default 0.005, fitted)", .defaultValue = 0.005f,
     .lo = 0.0f, .hi = 1.0f, .loOpen = true, .rangeText = "in (0, 1]", .clampLo = 1e-4f, .up = Key::H, .down = Key::G,
     .variants = kFar | kBoth, .fitGrid = kEpsilonGrid, .quickFitGrid = kEpsilonQuickGrid},
    {.key = "neighbourhood", .help = "HAAO near: square (default) or random", .kind = ParameterKind::Choice,
     .defaultValue = 0.0f, .lo = 0.0f, .hi = 1.0f, .rangeText = "square or random", .clampLo = 0.0f,
     .choices = {"square", "random"}, .alias = "neighborhood", .up = Key::F7, .variants = kNear | kBoth},
    {.key = "coarseFactor", .help = "HAAO far: downsampling of the coarse ND-buffer, 2..16 (default 4)",
     .kind = ParameterKind::Integer, .defaultValue = 4.0f, .lo = 2.0f, .hi = 16.0f, .rangeText = "a whole number 2 to 16",
     .clampLo = 2.0f, .rebuilds = true, .variants = kFar | kBoth},
};
const ParameterSpec& kEpsilon = kParameters[0];
const ParameterSpec& kNeighbourhood = kParameters[1];
const ParameterSpec& kCoarseFactor = kParameters[2];

constexpr std::string_view kPasses[] = {"haao.coarse", "haao"};
constexpr SweepCase kSweeps[] = {
    {.variant = 0, .key = "haao-near-square", .name = "HAAONearSquare", .setKey = "neighbourhood", .setValue = 0, .tradeoffSamples = {36}, .strength = 0.18f},
    {.variant = 0, .key = "haao-near-random", .name = "HAAONearRandom", .setKey = "neighbourhood", .setValue = 1, .tradeoffSamples = {32}, .strength = 0.35f},
    {.variant = 1, .key = "haao-far", .name = "HAAOFar", .tradeoffSamples = {36}, .strength = 0.35f},
    {.variant = 2, .key = "haao-combined", .name = "HAAOCombined", .tradeoffSamples = {36}, .strength = 0.18f},
};
constexpr BenchmarkCase kBenchmarks[] = {{0, "HAAONear", 16}, {1, "HAAOFar", 16}, {2, "HAAOCombined", 16}};

glm::vec4 sizeOf(std::uint32_t w, std::uint32_t h) { return {float(w), float(h), 1.0f / float(w), 1.0f / float(h)}; }
std::uint32_t coarseSide(std::uint32_t side, std::uint32_t factor) { return std::max(1u, (side + factor - 1) / factor); }

class HAAOTechnique final : public AOTechnique {
public:
    explicit HAAOTechnique(const TechniqueServices& s) : s_(s) {
        program_ = buildFullscreenProgram(s.device, s.resources, "haao.frag");
        downsampleProgram_ = buildFullscreenProgram(s.device, s.resources, "downsample.frag");
        pipeline_ = s.device.createPipeline(fullscreenPipeline(program_, "haao"));
        downsamplePipeline_ = s.device.createPipeline(fullscreenPipeline(downsampleProgram_, "downsample"));
        constants_ = createConstantBuffer(s.device, sizeof(HAAOConstants), "ao.haao");
        coarseView_ = createConstantBuffer(s.device, sizeof(AOViewConstants), "ao.view.coarse");
    }
    ~HAAOTechnique() override {
        for (auto b : {constants_, coarseView_}) s_.device.destroyBuffer(b);
        for (auto p : {pipeline_, downsamplePipeline_}) s_.device.destroyPipeline(p);
        for (auto p : {program_, downsampleProgram_}) s_.device.destroyProgram(p);
    }

    FGResource addPasses(const TechniqueGraph& g) override {
        normal_ = g.normal, depth_ = g.depth, coarse_ = {};
        far_ = g.variant != 0;
        if (far_) {
            const auto f = std::uint32_t(g.settings.parameter(kCoarseFactor.key));
            const std::uint32_t cw = coarseSide(g.width, f), ch = coarseSide(g.height, f);
            g.addPass("haao.coarse",
                [&](FGBuilder& b) { b.read(normal_); b.read(depth_); coarse_ = b.create({"haao.coarse", cw, ch, Format::RGBA32F}); },
                [this](FGContext& c) {
                    c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(normal_), s_.pointSampler);
                    c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth_), s_.pointSampler);
                    drawFullscreen(c, downsamplePipeline_, c.rtv(coarse_), coarseView_, constants_);
                });
        }
        g.addPass("haao",
            [&](FGBuilder& b) {
                b.read(normal_);
                b.read(depth_);
                if (far_) b.read(coarse_);
                raw_ = b.create({"ao.raw", g.aoWidth, g.aoHeight, Format::R16F});
            },
            [this](FGContext& c) {
                c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(normal_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_NOISE, s_.noise, s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_COARSE, far_ ? c.srv(coarse_) : ShaderResourceViewHandle{}, s_.pointSampler);
                drawFullscreen(c, pipeline_, c.rtv(raw_), s_.view, constants_);
                c.ctx.setShaderResource(RTGI_TEX_AO_COARSE, {});
            });
        return raw_;
    }

    void update(CRenderContext& ctx, const TechniqueFrame& f) override {
        const AOSettings& s = f.settings;
        HAAOConstants k;
        k.radius = s.radius;
        k.strength = s.strength;
        k.epsilon = s.parameter(kEpsilon.key);
        k.coarseFactor = s.parameter(kCoarseFactor.key);
        k.samples = s.samples;
        k.neighbourhood = int(s.parameter(kNeighbourhood.key));
        k.mode = f.variant;
        ctx.updateBuffer(constants_, &k, sizeof k);
        if (far_) {
            AOViewConstants v = f.view;
            const auto factor = std::uint32_t(k.coarseFactor);
            const auto gw = std::uint32_t(v.gbufferSize.x), gh = std::uint32_t(v.gbufferSize.y);
            v.targetSize = sizeOf(coarseSide(gw, factor), coarseSide(gh, factor));
            ctx.updateBuffer(coarseView_, &v, sizeof v);
        }
    }

    std::vector<FGResource> intermediates() const override {
        return coarse_.valid() ? std::vector<FGResource>{coarse_} : std::vector<FGResource>{};
    }

private:
    TechniqueServices s_;
    ProgramHandle program_, downsampleProgram_;
    PipelineHandle pipeline_, downsamplePipeline_;
    BufferHandle constants_, coarseView_;
    FGResource normal_, depth_, coarse_, raw_;
    bool far_ = false;
};

} // namespace

extern const TechniqueModule kModule_haao;
const TechniqueModule kModule_haao = {
    .name = "haao",
    .parameters = kParameters,
    .passes = kPasses,
    .sweeps = kSweeps,
    .benchmarks = kBenchmarks,
    .create = createTechnique<HAAOTechnique>,
};

} // namespace rtgi::ao
