#include "ao/techniques/RTAOTechnique.h"

#include <algorithm>

#include "ao/CSceneRays.h"
#include "ao/techniques/OnePass.h"
#include "core/Error.h"

namespace rtgi::ao {
using namespace render;

namespace {

constexpr std::string_view kPasses[] = {"rtao"};
constexpr SweepCase kSweeps[] = {{.variant = 0, .key = "rtao", .name = "RTAO", .tradeoffSamples = {2, 4, 8}, .strength = 1.0f}};
constexpr BenchmarkCase kBenchmarks[] = {{0, "RTAO4", 4}, {0, "RTAO8", 8}};

class RTAOTechnique final : public OnePassTechnique {
public:
    explicit RTAOTechnique(const TechniqueServices& s) : OnePassTechnique(s, "rtao", "rtao.frag", sizeof(RTAOConstants)) {}

    void update(CRenderContext& ctx, const TechniqueFrame& f) override {
        rays_ = f.sceneRays;
        upload(ctx, rtaoConstants(f.settings, f.frameIndex));
    }

private:
    void beforeDraw(CRenderContext& ctx) override {
        if (!rays_) throw Error("rtao", "no scene rays this frame (the renderer builds them for modules that trace the scene)");
        rays_->bind(ctx);
    }
    void afterDraw(CRenderContext& ctx) override { rays_->unbind(ctx); }

    const CSceneRays* rays_ = nullptr;
};

} // namespace

RTAOConstants rtaoConstants(const AOSettings& s, std::uint64_t frameIndex) {
    RTAOConstants k;
    k.radius = s.radius;
    k.strength = s.strength;
    k.rays = std::clamp(s.samples, 1, 256);
    // Every frame new rays: the shader's sequence index is frame * rays + ray, modulo 2^32.
    k.frame = std::uint32_t(frameIndex);
    return k;
}

extern const TechniqueModule kModule_rtao;
const TechniqueModule kModule_rtao = {
    .name = "rtao",
    .parameters = {},
    .passes = kPasses,
    .sweeps = kSweeps,
    .benchmarks = kBenchmarks,
    .create = createTechnique<RTAOTechnique>,
    .denoisedByDefault = true,
    .tracesScene = true,
};

} // namespace rtgi::ao
