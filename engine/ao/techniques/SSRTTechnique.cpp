#include "ao/techniques/SSRTTechnique.h"

#include <algorithm>

#include "ao/NearestSurfaceChain.h"
#include "ao/techniques/OnePass.h"

namespace rtgi::ao {
using namespace render;

namespace {

// The screen-space limit's thicknesses in rtgi-tradeoff, in radii.
constexpr float kThicknessGrid[] = {0.1f, 0.2f, 0.4f, 0.8f, 1.6f};
constexpr float kThicknessQuickGrid[] = {0.4f};

constexpr ParameterSpec kParameters[] = {
    {.key = "rayThickness", .help = "SSRT: thickness of every depth sample as an occluder, in radii (default 0.4, fitted)",
     .defaultValue = 0.4f, .lo = 0.0f, .hi = 100.0f, .loOpen = true, .rangeText = "in (0, 100]", .clampLo = 0.01f,
     .fitGrid = kThicknessGrid, .quickFitGrid = kThicknessQuickGrid},
    {.key = "maxSteps", .help = "SSRT: depth samples a ray at most, 1..1024 (default 64; a longer ray spaces them out)",
     .kind = ParameterKind::Integer, .defaultValue = 64.0f, .lo = 1.0f, .hi = 1024.0f,
     .rangeText = "a whole number 1 to 1024", .clampLo = 1.0f},
    {.key = "hierarchicalDepth",
     .help = "SSRT: skip open space by a hierarchy of the nearest surfaces, off or on (default on; the same picture, faster)",
     .kind = ParameterKind::Choice, .defaultValue = 1.0f, .lo = 0.0f, .hi = 1.0f, .rangeText = "off or on",
     .clampLo = 0.0f, .choices = {"off", "on"}, .rebuilds = true},
};
const ParameterSpec& kThickness = kParameters[0];
const ParameterSpec& kMaxSteps = kParameters[1];
const ParameterSpec& kHierarchical = kParameters[2];

constexpr std::string_view kPasses[] = {CNearestSurfaceChain::kPass, CNearestSurfaceChain::kChainPass, "ssrt"};
constexpr SweepCase kSweeps[] = {{.variant = 0, .key = "ssrt", .name = "SSRT", .tradeoffSamples = {2, 4, 8}, .strength = 1.0f}};
// SSRT4Linear: the march testing every sample, against which the hierarchy's gain is measured.
constexpr BenchmarkCase kBenchmarks[] = {
    {0, "SSRT4", 4}, {0, "SSRT8", 8}, {0, "SSRT4Linear", 4, false, "hierarchicalDepth", 0.0f}};

class SSRTTechnique final : public OnePassTechnique {
public:
    explicit SSRTTechnique(const TechniqueServices& s)
        : OnePassTechnique(s, "ssrt", "ssrt.frag", sizeof(SSRTConstants), ScreenBound::Yes) {}
    void update(CRenderContext& ctx, const TechniqueFrame& f) override {
        SSRTConstants k = ssrtConstants(f.settings, f.frameIndex);
        k.depthLevels = screenBoundLevels();
        upload(ctx, k);
    }

private:
    bool usesScreenBound(const AOSettings& s) const override { return s.parameter(kHierarchical.key) > 0.5f; }
};

} // namespace

SSRTConstants marchConstants(const AOSettings& s, std::uint64_t frameIndex, std::string_view thicknessKey,
                             std::string_view stepsKey) {
    SSRTConstants k;
    k.radius = s.radius;
    k.strength = s.strength;
    k.thickness = s.parameter(thicknessKey) * s.radius;
    k.rays = std::clamp(s.samples, 1, 256);
    k.maxSteps = int(s.parameter(stepsKey));
    // Every frame new rays, whether or not the renderer accumulates: the shader's sequence
    // index is frame * rays + ray, modulo 2^32 (the sequence's period).
    k.frame = std::uint32_t(frameIndex);
    return k;
}

SSRTConstants ssrtConstants(const AOSettings& s, std::uint64_t frameIndex) {
    return marchConstants(s, frameIndex, kThickness.key, kMaxSteps.key);
}

extern const TechniqueModule kModule_ssrt;
const TechniqueModule kModule_ssrt = {
    .name = "ssrt",
    .parameters = kParameters,
    .passes = kPasses,
    .sweeps = kSweeps,
    .benchmarks = kBenchmarks,
    .create = createTechnique<SSRTTechnique>,
    // A few rays a pixel, new ones each frame: the denoise and the accumulation make the picture.
    .denoisedByDefault = true,
};

} // namespace rtgi::ao
