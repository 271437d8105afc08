#include "ao/techniques/HybridTechnique.h"

#include <cstring>

#include "ao/CSceneRays.h"
#include "ao/NearestSurfaceChain.h"
#include "ao/techniques/OnePass.h"
#include "core/Error.h"

namespace rtgi::ao {
using namespace render;

namespace {

// In radii, as ssrt's rayThickness.
constexpr float kThicknessGrid[] = {0.05f, 0.1f, 0.2f, 0.4f, 0.8f};
constexpr float kThicknessQuickGrid[] = {0.05f};

constexpr ParameterSpec kParameters[] = {
    {.key = "hybridThickness",
     .help = "Hybrid: thickness of a depth sample; a ray passing further behind one goes to the BVH, in radii (default 0.05, fitted)",
     .defaultValue = 0.05f, .lo = 0.0f, .hi = 100.0f, .loOpen = true, .rangeText = "in (0, 100]", .clampLo = 0.01f,
     .fitGrid = kThicknessGrid, .quickFitGrid = kThicknessQuickGrid},
    {.key = "hybridSteps", .help = "Hybrid: depth samples a ray at most on screen, 1..1024 (default 64)",
     .kind = ParameterKind::Integer, .defaultValue = 64.0f, .lo = 1.0f, .hi = 1024.0f,
     .rangeText = "a whole number 1 to 1024", .clampLo = 1.0f},
};
const ParameterSpec& kThickness = kParameters[0];
const ParameterSpec& kSteps = kParameters[1];

constexpr std::string_view kPasses[] = {CNearestSurfaceChain::kPass, CNearestSurfaceChain::kChainPass, "hybrid"};
constexpr SweepCase kSweeps[] = {{.variant = 0, .key = "hybrid", .name = "Hybrid", .tradeoffSamples = {2, 4, 8}, .strength = 1.0f}};
constexpr BenchmarkCase kBenchmarks[] = {{0, "Hybrid4", 4}, {0, "Hybrid8", 8}};

// hybrid.frag's HybridCounts (std430).
struct Counts {
    std::uint32_t cast = 0, traced = 0;
};

class HybridTechnique final : public OnePassTechnique {
public:
    explicit HybridTechnique(const TechniqueServices& s) : OnePassTechnique(s, "hybrid", "hybrid.frag", sizeof(HybridConstants),
                                                                    ScreenBound::Yes) {
        const Counts zero;
        counts_ = s.device.createBuffer(
            {.size = sizeof(Counts), .usage = BufferUsage::Dynamic, .bind = Bind::Storage, .initialData = &zero, .label = "ao.hybrid.counts"});
    }
    ~HybridTechnique() override { s_.device.destroyBuffer(counts_); }

    void update(CRenderContext& ctx, const TechniqueFrame& f) override {
        rays_ = f.sceneRays;
        HybridConstants k = hybridConstants(f.settings, f.frameIndex);
        k.depthLevels = screenBoundLevels();
        upload(ctx, k);
    }

    std::optional<RayCounts> rayCounts(CRenderContext& ctx) override {
        std::vector<std::byte> bytes;
        if (!ctx.readBuffer(counts_, bytes) || bytes.size() < sizeof(Counts)) return std::nullopt;
        Counts c;
        std::memcpy(&c, bytes.data(), sizeof c);
        return RayCounts{c.cast, c.traced};
    }

private:
    void beforeDraw(CRenderContext& ctx) override {
        if (!rays_) throw Error("hybrid", "no scene rays this frame (the renderer builds them for modules that trace the scene)");
        rays_->bind(ctx);
        const Counts zero;
        ctx.updateBuffer(counts_, &zero, sizeof zero);
        ctx.setStorageBuffer(RTGI_BUF_HYBRID_COUNTS, counts_);
    }
    void afterDraw(CRenderContext& ctx) override {
        rays_->unbind(ctx);
        ctx.setStorageBuffer(RTGI_BUF_HYBRID_COUNTS, {});
    }

    BufferHandle counts_;
    const CSceneRays* rays_ = nullptr;
};

} // namespace

HybridConstants hybridConstants(const AOSettings& s, std::uint64_t frameIndex) {
    return marchConstants(s, frameIndex, kThickness.key, kSteps.key);
}

extern const TechniqueModule kModule_hybrid;
const TechniqueModule kModule_hybrid = {
    .name = "hybrid",
    .parameters = kParameters,
    .passes = kPasses,
    .sweeps = kSweeps,
    .benchmarks = kBenchmarks,
    .create = createTechnique<HybridTechnique>,
    .denoisedByDefault = true,
    .tracesScene = true,
};

} // namespace rtgi::ao
