#include "ao/techniques/SSAOTechnique.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "ao/Deinterleave.h"
#include "ao/DepthMipChain.h"
#include "ao/FullscreenPass.h"
#include "ao/techniques/AOTechnique.h"
#include "core/Error.h"
#include "render/CShaderSource.h"

namespace rtgi::ao {
using namespace render;

namespace {

constexpr float kFalloffGrid[] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f, 8.0f};
constexpr float kFalloffQuickGrid[] = {0.5f, 2.0f};

constexpr ParameterSpec kParameters[] = {
    {.key = "falloff", .help = "SSAO falloff k in 1/(1 + zd^2 k), zd in radii (default 1, fitted)", .defaultValue = 1.0f,
     .lo = 0.0f, .hi = 1e6f, .rangeText = ">= 0", .clampLo = 0.0f, .up = Key::Period, .down = Key::Comma,
     .fromZero = 0.25f, .snapBelow = 0.01f, .fitGrid = kFalloffGrid, .quickFitGrid = kFalloffQuickGrid},
    {.key = "bias", .help = "SSAO offset along the normal, in radii (default 0.02)", .defaultValue = 0.02f,
     .lo = 0.0f, .hi = 1.0f, .rangeText = "in [0, 1]", .clampLo = 0.0f},
    {.key = "depthMip", .help = "SSAO: samples far from their pixel read a coarser depth level (default off)",
     .kind = ParameterKind::Choice, .defaultValue = 0.0f, .lo = 0.0f, .hi = 1.0f, .rangeText = "off or on",
     .clampLo = 0.0f, .choices = {"off", "on"}, .rebuilds = true},
    {.key = "deinterleave",
     .help = "SSAO in 16 layers of one sample pattern each (Deinterleave.h): off (default), layers (samples read "
             "the pixel's quarter-size depth layer), order (layer order, full-resolution depth)",
     .kind = ParameterKind::Choice, .defaultValue = 0.0f, .lo = 0.0f, .hi = 2.0f, .rangeText = "off, layers or order",
     .clampLo = 0.0f, .choices = {"off", "layers", "order"}, .rebuilds = true},
};
const ParameterSpec& kFalloff = kParameters[0];
const ParameterSpec& kBias = kParameters[1];
const ParameterSpec& kDepthMip = kParameters[2];
const ParameterSpec& kDeinterleave = kParameters[3];

constexpr std::string_view kPasses[] = {CDepthMipChain::kPass, CDeinterleave::kSplitPass, "ssao", CDeinterleave::kJoinPass};
constexpr SweepCase kSweeps[] = {{.variant = 0, .key = "ssao", .name = "SSAO", .tradeoffSamples = {8, 16, 32}, .strength = 1.4f}};
constexpr BenchmarkCase kBenchmarks[] = {
    {0, "SSAO8", 8}, {0, "SSAO16", 16}, {0, "SSAO32", 32}, {0, "SSAO32blur", 32, true}};

float halton(std::uint32_t index, std::uint32_t base) {
    float f = 1.0f, r = 0.0f;
    for (; index > 0; index /= base) {
        f /= float(base);
        r += f * float(index % base);
    }
    return r;
}

// Sample points in the unit ball: a Halton sequence, so any prefix of n samples is well
// spread (n = 8 and n = 256 read the same kernel). Radii 0.1..1 weighted towards the
// centre put more samples where occlusion is strongest (inside and on the sphere, thesis
// 3.1.4); every eighth sample lies on the sphere itself.
void fillKernel(glm::vec4 (&kernel)[256]) {
    for (std::uint32_t i = 0; i < 256; ++i) {
        const float z = 1.0f - 2.0f * halton(i + 1, 2), phi = 6.2831853f * halton(i + 1, 3);
        const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        float r = i % 8 == 7 ? 1.0f : 0.1f + 0.9f * halton(i + 1, 5) * halton(i + 1, 5);
        kernel[i] = glm::vec4(s * std::cos(phi) * r, s * std::sin(phi) * r, z * r, r);
    }
}

void setScalars(SSAOConstants& k, const AOSettings& s) {
    k.radius = s.radius;
    k.falloff = s.parameter(kFalloff.key);
    k.strength = s.strength;
    k.bias = s.parameter(kBias.key);
    k.samples = s.samples;
}

class SSAOTechnique final : public AOTechnique {
public:
    explicit SSAOTechnique(const TechniqueServices& s)
        : s_(s), mips_(s.device, s.resources, s.view), split_(s.device, s.resources, s.view) {
        constants_ = createConstantBuffer(s.device, sizeof(SSAOConstants), "ao.ssao");
        fillKernel(data_.kernel);
        // The default configuration up front: a shader error shows at start-up.
        pipeline_ = variant(data_.samples, false, false, 0);
    }
    ~SSAOTechnique() override {
        s_.device.destroyBuffer(constants_);
        for (auto& [key, v] : variants_) {
            s_.device.destroyPipeline(v.second);
            s_.device.destroyProgram(v.first);
        }
    }

    FGResource addPasses(const TechniqueGraph& g) override {
        depthMip_ = g.settings.parameter(kDepthMip.key) > 0.5f;
        deinterleave_ = int(g.settings.parameter(kDeinterleave.key) + 0.5f);
        levels_ = 1;
        chain_ = {}, depthLayers_ = {};
        if (depthMip_) {
            levels_ = CDepthMipChain::layout(g.width, g.height).levels;
            chain_ = mips_.addPass(g.addPass, g.depth, g.width, g.height);
        }
        if (deinterleave_ == 1) depthLayers_ = split_.addDepthLayers(g.addPass, g.depth, g.width, g.height);
        // Deinterleaved, the pass renders the AO buffer's 16 layers and a pass after it
        // puts them back together.
        const bool layered = deinterleave_ != 0;
        const std::uint32_t tw = layered ? CDeinterleave::atlasSide(g.aoWidth) : g.aoWidth;
        const std::uint32_t th = layered ? CDeinterleave::atlasSide(g.aoHeight) : g.aoHeight;
        g.addPass("ssao",
            [&](FGBuilder& b) {
                b.read(g.normal);
                b.read(g.depth);
                if (depthMip_) b.read(chain_);
                if (depthLayers_.valid()) b.read(depthLayers_);
                normal_ = g.normal, depth_ = g.depth;
                raw_ = b.create({layered ? "ao.layers" : "ao.raw", tw, th, Format::R16F});
            },
            [this](FGContext& c) {
                c.ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(normal_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(depth_), s_.pointSampler);
                c.ctx.setShaderResource(RTGI_TEX_AO_NOISE, s_.noise, s_.pointSampler);
                if (depthMip_) c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH_CHAIN, c.srv(chain_), s_.pointSampler);
                if (depthLayers_.valid()) c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH_LAYERS, c.srv(depthLayers_), s_.pointSampler);
                drawFullscreen(c, pipeline_, c.rtv(raw_), s_.view, constants_);
                if (depthMip_) c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH_CHAIN, {});
                if (depthLayers_.valid()) c.ctx.setShaderResource(RTGI_TEX_AO_DEPTH_LAYERS, {});
            });
        return layered ? split_.addReinterleave(g.addPass, raw_, g.aoWidth, g.aoHeight) : raw_;
    }

    void update(CRenderContext& ctx, const TechniqueFrame& f) override {
        setScalars(data_, f.settings);
        // 7 is prime to 16: frames 0..15 visit every offset, neighbours far apart.
        data_.noiseOffset = f.temporal ? int((f.frameIndex * 7) % 16) : 0;
        data_.depthLevels = levels_;
        ctx.updateBuffer(constants_, &data_, sizeof data_);
        pipeline_ = variant(data_.samples, f.view.projectionScale.z > 0.5f, depthMip_, deinterleave_);
    }

private:
    // The program and pipeline for a sample count, camera mode and build, made on first use.
    PipelineHandle variant(int samples, bool ortho, bool depthMip, int deinterleave) {
        samples = std::clamp(samples, 1, 256);
        auto& v = variants_[{samples, ortho, depthMip, deinterleave}];
        if (!v.second) {
            const std::string defines =
                ssaoDefines(samples, ortho, depthMip) + "#define DEINTERLEAVE " + std::to_string(deinterleave) + "\n";
            v.first = s_.device.createProgram(loadProgramSources(s_.resources, "fullscreen.vert", "ssao.frag", defines));
            if (!v.first) throw Error("ssao.frag (" + std::to_string(samples) + " samples)", "shader program failed to build (see the log)");
            v.second = s_.device.createPipeline(fullscreenPipeline(v.first, "ssao"));
        }
        return v.second;
    }

    TechniqueServices s_;
    std::map<std::tuple<int, bool, bool, int>, std::pair<ProgramHandle, PipelineHandle>> variants_;
    PipelineHandle pipeline_;   // this frame's
    CDepthMipChain mips_;
    CDeinterleave split_;
    bool depthMip_ = false;     // of the last build
    int deinterleave_ = 0;      // of the last build: 0 off, 1 layers, 2 layer order only
    int levels_ = 1;
    FGResource chain_, depthLayers_;
    BufferHandle constants_;
    SSAOConstants data_;
    FGResource normal_, depth_, raw_;
};

} // namespace

SSAOConstants ssaoConstants(const AOSettings& s) {
    SSAOConstants k;
    setScalars(k, s);
    fillKernel(k.kernel);
    return k;
}

std::string ssaoDefines(int samples, bool ortho, bool depthMip) {
    return "#define SAMPLES " + std::to_string(std::clamp(samples, 1, 256)) + "\n#define ORTHO " + (ortho ? "1" : "0") +
           "\n#define DEPTH_MIP " + (depthMip ? "1" : "0") + "\n";
}

extern const TechniqueModule kModule_ssao;
const TechniqueModule kModule_ssao = {
    .name = "ssao",
    .parameters = kParameters,
    .passes = kPasses,
    .sweeps = kSweeps,
    .benchmarks = kBenchmarks,
    .create = createTechnique<SSAOTechnique>,
};

} // namespace rtgi::ao
