#include "ao/techniques/HorizonTechnique.h"

#include <algorithm>
#include <memory>
#include <string>

#include "ao/DepthMipChain.h"
#include "ao/FullscreenPass.h"
#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {
using namespace render;

namespace {

constexpr std::uint8_t kGTAO = 1u << 0, kBitmask = 1u << 1;

// The fit's grids are kept small: every point is a render of each fitting view at every
// strength, and the horizon methods have several parameters. finalPower is not fitted
// (strength already scales the curve, and 1 keeps the cosine-weighted integral).
constexpr float kSlicesGrid[] = {2, 4};
constexpr float kSlicesQuickGrid[] = {2};
constexpr float kFalloffRangeGrid[] = {0.0f, 0.3f, 0.6f};
constexpr float kFalloffRangeQuickGrid[] = {0.3f};
constexpr float kThinOccluderGrid[] = {0.0f, 0.5f};
constexpr float kThinOccluderQuickGrid[] = {0.0f};
constexpr float kThicknessGrid[] = {0.2f, 0.4f, 0.8f, 1.6f};
constexpr float kThicknessQuickGrid[] = {0.4f};

constexpr ParameterSpec kParameters[] = {
    {.key = "slices", .help = "GTAO/bitmask: screen-space directions per pixel, 1..16 (default 2, fitted)",
     .kind = ParameterKind::Integer, .defaultValue = 2.0f, .lo = 1.0f, .hi = 16.0f, .rangeText = "a whole number 1 to 16",
     .clampLo = 1.0f, .up = Key::U, .down = Key::Y, .step = 2.0f, .fromZero = 1.0f, .variants = kGTAO | kBitmask,
     .fitGrid = kSlicesGrid, .quickFitGrid = kSlicesQuickGrid},
    {.key = "falloffRange", .help = "GTAO: outer fraction of the radius over which occluders fade out (default 0, fitted)",
     .defaultValue = 0.0f, .lo = 0.0f, .hi = 1.0f, .rangeText = "in [0, 1]", .clampLo = 0.0f, .up = Key::X,
     .down = Key::Z, .fromZero = 0.05f, .snapBelow = 0.06f, .variants = kGTAO, .fitGrid = kFalloffRangeGrid,
     .quickFitGrid = kFalloffRangeQuickGrid},
    {.key = "thinOccluder", .help = "GTAO: how fast the horizon falls back behind an occluder, 0 (infinitely thick) to 1 (default 0, fitted)",
     .defaultValue = 0.0f, .lo = 0.0f, .hi = 1.0f, .rangeText = "in [0, 1]", .clampLo = 0.0f, .up = Key::Num9,
     .down = Key::Num8, .fromZero = 0.05f, .snapBelow = 0.06f, .variants = kGTAO, .fitGrid = kThinOccluderGrid,
     .quickFitGrid = kThinOccluderQuickGrid},
    {.key = "thickness", .help = "bitmask: thickness of every depth sample as an occluder, in radii (default 0.8, fitted)",
     .defaultValue = 0.8f, .lo = 0.0f, .hi = 100.0f, .rangeText = "in [0, 100]", .clampLo = 0.0f, .up = Key::T,
     .down = Key::F, .fromZero = 0.05f, .snapBelow = 0.01f, .variants = kBitmask, .fitGrid = kThicknessGrid,
     .quickFitGrid = kThicknessQuickGrid},
    {.key = "radiusMultiplier", .help = "GTAO/bitmask: scales the AO radius (default 1: the radius the reference's rays have)",
     .defaultValue = 1.0f, .lo = 0.0f, .hi = 10.0f, .loOpen = true, .rangeText = "in (0, 10]", .clampLo = 0.01f,
     .up = Key::O, .down = Key::N, .variants = kGTAO | kBitmask},
    {.key = "finalPower", .help = "GTAO/bitmask: visibility raised to this power (default 1: the cosine-weighted value)",
     .defaultValue = 1.0f, .lo = 0.0f, .hi = 10.0f, .loOpen = true, .rangeText = "in (0, 10]", .clampLo = 0.01f,
     .up = Key::Num0, .down = Key::End, .variants = kGTAO | kBitmask},
    {.key = "bentNormals",
     .help = "GTAO/bitmask: also write bent normals, the mean unoccluded direction (--view bent shows them; default off)",
     .kind = ParameterKind::Choice, .defaultValue = 0.0f, .lo = 0.0f, .hi = 1.0f, .rangeText = "off or on",
     .clampLo = 0.0f, .choices = {"off", "on"}, .up = Key::Enter, .rebuilds = true, .variants = kGTAO | kBitmask},
};
const ParameterSpec& kSlices = kParameters[0];
const ParameterSpec& kFalloffRange = kParameters[1];
const ParameterSpec& kThinOccluder = kParameters[2];
const ParameterSpec& kThickness = kParameters[3];
const ParameterSpec& kRadiusMultiplier = kParameters[4];
const ParameterSpec& kFinalPower = kParameters[5];
const ParameterSpec& kBentNormals = kParameters[6];

constexpr std::string_view kPasses[] = {CDepthMipChain::kPass, "horizon"};
constexpr SweepCase kSweeps[] = {
    {.variant = 0, .key = "gtao", .name = "GTAO", .tradeoffSamples = {8, 16, 32}, .strength = 1.4f},
    {.variant = 1, .key = "bitmask", .name = "Bitmask", .tradeoffSamples = {8, 16, 32}, .strength = 1.4f},
};
constexpr BenchmarkCase kBenchmarks[] = {{0, "GTAO16", 16}, {0, "GTAO32", 32}, {1, "Bitmask16", 16}, {1, "Bitmask32", 32}};

class HorizonTechnique final : public AOTechnique {
public:
    explicit HorizonTechnique(const TechniqueServices& s) : s_(s), mips_(s.device, s.resources, s.view) {
        pipeline(false);
        constants_ = createConstantBuffer(s.device, sizeof(HorizonConstants), "ao.horizon");
    }
    ~HorizonTechnique() override {
        s_.device.destroyBuffer(constants_);
        for (int bent = 0; bent < 2; ++bent) {
            if (pipelines_[bent]) s_.device.destroyPipeline(pipelines_[bent]);
            if (programs_[bent]) s_.device.destroyProgram(programs_[bent]);
        }
    }

    FGResource addPasses(const TechniqueGraph& g) override {
        normal_ = g.normal, depth_ = g.depth;
        levels_ = CDepthMipChain::layout(g.width, g.height).levels;
        chain_ = mips_.addPass(g.addPass, g.depth, g.width, g.height);
        const bool bent = g.settings.parameter(kBentNormals.key) > 0.5f;
        bent_ = {};
        g.addPass("horizon",
            [&, bent](FGBuilder& b) {
                b.read(normal_);
                b.read(depth_);
                if (chain_.index != depth_.index) b.read(chain_);
                raw_ = b.create({"ao.raw", g.aoWidth, g.aoHeight, Format::R16F});
                if (bent) bent_ = b.create({"ao.bentNormals", g.aoWidth, g.aoHeight, Format::RGBA16F});
            },
            [this](FGContext& c) {
                c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(normal_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH_CHAIN, c.srv(chain_), s_.pointSampler);
                if (bent_.valid())
                    drawFullscreen(c.ctx, pipeline(true), {c.rtv(raw_), c.rtv(bent_)}, s_.view, constants_);
                else
                    drawFullscreen(c, pipeline(false), c.rtv(raw_), s_.view, constants_);
                c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH_CHAIN, {});
            });
        return raw_;
    }

    FGResource bentNormals() const override { return bent_; }

private:
    // The horizon pass's pipeline with or without the bent-normal target, built on first use
    // (most frames never ask for bent normals).
    PipelineHandle pipeline(bool bent) {
        const int i = bent ? 1 : 0;
        if (!pipelines_[i]) {
            programs_[i] = buildFullscreenProgram(s_.device, s_.resources, "horizon.frag",
                                                  "#define BENT_NORMALS " + std::to_string(i) + "\n");
            pipelines_[i] = s_.device.createPipeline(fullscreenPipeline(programs_[i], "horizon"));
        }
        return pipelines_[i];
    }

    void update(CRenderContext& ctx, const TechniqueFrame& f) override {
        const HorizonConstants k = horizonConstants(f.settings, f.variant, f.frameIndex, levels_);
        ctx.updateBuffer(constants_, &k, sizeof k);
    }

    TechniqueServices s_;
    CDepthMipChain mips_;
    ProgramHandle programs_[2];     // [BENT_NORMALS]
    PipelineHandle pipelines_[2];
    BufferHandle constants_;
    FGResource normal_, depth_, chain_, raw_, bent_;
    int levels_ = 1;
};

} // namespace

HorizonConstants horizonConstants(const AOSettings& s, int variant, std::uint64_t frameIndex, int depthLevels) {
    HorizonConstants k;
    k.radius = s.radius * s.parameter(kRadiusMultiplier.key);
    k.strength = s.strength;
    k.falloffRange = s.parameter(kFalloffRange.key);
    k.thinOccluder = s.parameter(kThinOccluder.key);
    k.thickness = s.parameter(kThickness.key);
    k.finalPower = s.parameter(kFinalPower.key);
    k.slices = int(s.parameter(kSlices.key));
    k.steps = std::max(1, s.samples / (2 * k.slices));
    k.mode = variant;
    k.depthLevels = std::clamp(depthLevels, 1, CDepthMipChain::kMaxLevels);
    k.frame = std::uint32_t(frameIndex % 1024u);
    return k;
}

extern const TechniqueModule kModule_horizon;
const TechniqueModule kModule_horizon = {
    .name = "horizon",
    .parameters = kParameters,
    .passes = kPasses,
    .sweeps = kSweeps,
    .benchmarks = kBenchmarks,
    .create = createTechnique<HorizonTechnique>,
    // Few slices a frame, rotated each frame: the edge-aware denoise and the temporal
    // accumulation turn that into a converged picture.
    .denoisedByDefault = true,
};

} // namespace rtgi::ao
