// The frame graph on the null backend: exactly which targets each AO configuration
// allocates (names, sizes, formats, bytes), which passes run, that switching settings
// frees the old set, and CFrameGraph's own culling and aliasing rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>

#include "AOTestCases.h"
#include "framegraph/CFrameGraph.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;
using render::Format;

struct Alloc {
    std::string name;
    std::uint32_t w, h;
    Format format;
    std::size_t bytes;
    bool operator==(const Alloc&) const = default;
};
std::ostream& operator<<(std::ostream& o, const Alloc& a) {
    return o << "{" << a.name << " " << a.w << "x" << a.h << " " << render::toString(a.format) << " " << a.bytes << "}";
}

std::vector<Alloc> sorted(std::vector<Alloc> v) {
    std::sort(v.begin(), v.end(), [](const Alloc& a, const Alloc& b) { return a.name < b.name; });
    return v;
}
std::vector<Alloc> actual(const std::vector<FGAllocation>& in) {
    std::vector<Alloc> out;
    for (auto& a : in) out.push_back({a.name, a.width, a.height, a.format, a.bytes});
    return sorted(out);
}
std::size_t total(const std::vector<Alloc>& v) {
    std::size_t n = 0;
    for (auto& a : v) n += a.bytes;
    return n;
}

constexpr std::uint32_t W = 100, H = 60;   // not multiples of 4: coarse sizes round up

std::vector<Alloc> gbuffer(Format normal = Format::RGBA16F) {
    const std::size_t px = std::size_t(W) * H;
    return {{"gbuffer.normal", W, H, normal, px * (normal == Format::RGBA32F ? 16 : 8)},
            {"gbuffer.depth", W, H, Format::R32F, px * 4},
            {"gbuffer.albedo", W, H, Format::RGBA8, px * 4},
            {"gbuffer.zbuffer", W, H, Format::Depth32F, px * 4}};
}
std::vector<Alloc> plus(std::vector<Alloc> a, const std::vector<Alloc>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return sorted(a);
}

class FrameGraphAllocations : public ::testing::Test {
protected:
    void SetUp() override {
        rig_ = std::make_unique<TestRenderer>("null", W, H);
        RTGI_REQUIRE_RENDERER(*rig_);
        (*rig_)->add(makeBox({1, 1, 1}));
        (*rig_)->camera().lookAt({0, 1, 3}, {0, 0, 0});
        // What the device holds before the graph exists: the renderer's noise texture and
        // the test's frame target.
        baseBytes_ = (*rig_)->device().stats().textureBytes;
    }
    void TearDown() override {
        if (rig_ && *rig_) {
            EXPECT_EQ((*rig_)->device().validation().count(), 0u);
        }
    }
    void expectExactly(const AOSettings& s, const std::vector<Alloc>& expected, const std::vector<std::string>& passes) {
        (*rig_)->render(s);
        EXPECT_EQ(actual((*rig_)->ao().allocations()), sorted(expected));
        EXPECT_EQ((*rig_)->ao().executedPasses(), passes);
        EXPECT_EQ((*rig_)->device().stats().textureBytes, baseBytes_ + total(expected))
            << "the device holds more (or less) than the graph's allocations: an old set was not freed";
    }

    std::unique_ptr<TestRenderer> rig_;
    std::size_t baseBytes_ = 0;
};

const std::size_t kPx = std::size_t(W) * H;

TEST_F(FrameGraphAllocations, MethodNoneHoldsOnlyTheGBuffer) {
    expectExactly({.method = AOMethod::None}, gbuffer(), {"gbuffer", "composite"});
    EXPECT_FALSE((*rig_)->ao().occlusionTexture().valid());
    EXPECT_FALSE((*rig_)->ao().gbufferTextures().coarse.valid());
}

TEST_F(FrameGraphAllocations, SSAOWithoutBlurAddsTheRawTarget) {
    expectExactly({.method = AOMethod::SSAO}, plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "composite"});
}

TEST_F(FrameGraphAllocations, SSAOWithBlurFusesTheVerticalPassIntoTheComposite) {
    // The composite does the vertical taps over blur.h's (occlusion, depth) pairs: no
    // blur.v pass and no ao.blurred target, until a reader asks for the AO buffer.
    const std::vector<Alloc> fused = plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2},
                                                      {"ao.blurH", W, H, Format::RG16F, kPx * 4}});
    expectExactly({.method = AOMethod::SSAO, .blur = true}, fused, {"gbuffer", "ssao", "blur.h", "composite"});
    // The readback runs blur.v on demand into a target of its own, kept until the next rebuild.
    EXPECT_TRUE((*rig_)->ao().occlusionTexture().valid());
    const std::vector<Alloc> read = plus(fused, {{"ao.blurred", W, H, Format::R16F, kPx * 2}});
    EXPECT_EQ(actual((*rig_)->ao().allocations()), read);
    EXPECT_EQ((*rig_)->device().stats().textureBytes, baseBytes_ + total(read));
    EXPECT_EQ((*rig_)->ao().occlusionTexture(), (*rig_)->ao().fullResolutionOcclusion());
}

TEST_F(FrameGraphAllocations, SSAOWithBlurUnfusedAliasesRawAndBlurred) {
    // ao.raw lives from ssao to blur.h, ao.blurred from blur.v on: disjoint lifetimes and
    // equal descriptions, so they share one texture; ao.blurH overlaps both and does not.
    (*rig_)->ao().setFusedPasses(false);
    expectExactly({.method = AOMethod::SSAO, .blur = true},
                  plus(gbuffer(), {{"ao.raw+ao.blurred", W, H, Format::R16F, kPx * 2},
                                   {"ao.blurH", W, H, Format::RG16F, kPx * 4}}),
                  {"gbuffer", "ssao", "blur.h", "blur.v", "composite"});
}

// rtgi-bench's fetch floor runs as a probe pass: inside the frame right after the AO
// technique's passes, with a target of its own that nothing reads but the graph keeps,
// and gone again (with its target) once cleared.
TEST_F(FrameGraphAllocations, ProbePassRunsAfterTheTechniqueAndLeavesWithItsTarget) {
    int calls = 0;
    bool inputsValid = false;
    (*rig_)->ao().setProbePass([&](FGContext& c, const CAORenderer::ProbeInputs& in) {
        ++calls;
        inputsValid = in.normal.valid() && in.depth.valid() && c.rtv(in.target).valid() && in.view.valid() &&
                      in.noise.valid() && in.pointSampler.valid();
    });
    // The blurred frame: the composite does the vertical taps (no blur.v, no ao.blurred).
    expectExactly({.method = AOMethod::SSAO, .blur = true},
                  plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2},
                                   {"ao.blurH", W, H, Format::RG16F, kPx * 4},
                                   {"bench.probe", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "probe", "blur.h", "composite"});
    EXPECT_EQ(calls, 1);
    EXPECT_TRUE(inputsValid);
    (*rig_)->ao().setProbePass({});
    expectExactly({.method = AOMethod::SSAO}, plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "composite"});
    EXPECT_EQ(calls, 1);
}

TEST_F(FrameGraphAllocations, HalfResolutionHalvesTheAOTargets) {
    // The composite upsamples the half-resolution AO itself (blur.v stays: it runs at half
    // resolution); a reader of the full-resolution AO gets the upsample on demand.
    const std::uint32_t w = W / 2, h = H / 2;
    const std::vector<Alloc> half = plus(gbuffer(), {{"ao.raw+ao.blurred", w, h, Format::R16F, std::size_t(w) * h * 2},
                                                     {"ao.blurH", w, h, Format::RG16F, std::size_t(w) * h * 4}});
    expectExactly({.method = AOMethod::SSAO, .blur = true, .halfResolution = true}, half,
                  {"gbuffer", "ssao", "blur.h", "blur.v", "composite"});
    EXPECT_TRUE((*rig_)->ao().fullResolutionOcclusion().valid());
    EXPECT_EQ(actual((*rig_)->ao().allocations()), plus(half, {{"ao.upsampled", W, H, Format::R16F, kPx * 2}}));
    // Unfused, the upsample is a pass and a target of the graph.
    (*rig_)->ao().setFusedPasses(false);
    expectExactly({.method = AOMethod::SSAO, .blur = true, .halfResolution = true},
                  plus(half, {{"ao.full", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "blur.h", "blur.v", "upsample", "composite"});
}

TEST_F(FrameGraphAllocations, Fp32StoresNormalsInRGBA32F) {
    expectExactly({.method = AOMethod::SSAO, .fp32 = true},
                  plus(gbuffer(Format::RGBA32F), {{"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "composite"});
}

TEST_F(FrameGraphAllocations, HAAONearNeedsNoCoarseBuffer) {
    expectExactly({.method = AOMethod::HAAONear}, plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "haao", "composite"});
}

TEST_F(FrameGraphAllocations, HAAOFarAddsACoarseBufferRoundedUp) {
    const std::uint32_t cw = (W + 3) / 4, ch = (H + 3) / 4;   // 25 x 15
    const std::vector<Alloc> coarse = {{"haao.coarse", cw, ch, Format::RGBA32F, std::size_t(cw) * ch * 16},
                                       {"ao.raw", W, H, Format::R16F, kPx * 2}};
    expectExactly({.method = AOMethod::HAAOFar}, plus(gbuffer(), coarse), {"gbuffer", "haao.coarse", "haao", "composite"});
    expectExactly({.method = AOMethod::HAAOCombined}, plus(gbuffer(), coarse),
                  {"gbuffer", "haao.coarse", "haao", "composite"});
    const std::uint32_t c3w = (W + 2) / 3, c3h = (H + 2) / 3;   // coarse factor 3: 34 x 20
    expectExactly(AOSettings{.method = AOMethod::HAAOFar}.set("coarseFactor", 3),
                  plus(gbuffer(), {{"haao.coarse", c3w, c3h, Format::RGBA32F, std::size_t(c3w) * c3h * 16},
                                   {"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "haao.coarse", "haao", "composite"});
}

// GTAO and the bitmask read a depth MIP chain (ao/DepthMipChain.h): four halvings of the
// G-buffer's depth, rounded down (50x30, 25x15, 12x7, 6x3), stacked in one RGBA32F atlas
// 50 wide and 30 + 15 + 7 + 3 high, whatever the AO target's size.
TEST_F(FrameGraphAllocations, HorizonMethodsAddTheDepthChain) {
    const std::vector<Alloc> chain = {{"ao.depthChain", 50, 55, Format::RGBA32F, std::size_t(50) * 55 * 16}};
    const std::vector<std::string> passes = {"gbuffer", "depth.mip", "horizon", "composite"};
    for (AOMethod m : {AOMethod::GTAO, AOMethod::Bitmask}) {
        SCOPED_TRACE(std::string(toString(m)));
        // Denoising off: the technique's own passes (the denoiser's have tests of their own).
        expectExactly({.method = m, .denoise = false, .temporal = false}, plus(plus(gbuffer(), chain), {{"ao.raw", W, H, Format::R16F, kPx * 2}}), passes);
        expectExactly({.method = m, .denoise = false, .temporal = false, .halfResolution = true},
                      plus(plus(gbuffer(), chain), {{"ao.raw", W / 2, H / 2, Format::R16F, kPx / 2}}), passes);
    }
}

// SSAO's depthMip option reads the same chain; off (its default) the graph has none.
TEST_F(FrameGraphAllocations, SSAODepthMipAddsTheDepthChain) {
    const std::vector<Alloc> chain = {{"ao.depthChain", 50, 55, Format::RGBA32F, std::size_t(50) * 55 * 16}};
    AOSettings s{.method = AOMethod::SSAO};
    s.set("depthMip", 1.0f);
    expectExactly(s, plus(plus(gbuffer(), chain), {{"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "depth.mip", "ssao", "composite"});
    s.set("depthMip", 0.0f);
    expectExactly(s, plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}}), {"gbuffer", "ssao", "composite"});
}

// SSAO's deinterleave option (ao/Deinterleave.h): "layers" splits the depth into 16 layers
// (an atlas of 4 x ceil(side / 4) texels a side) and renders the AO buffer's layers, which a
// pass after it puts back together; "order" renders the layers from the full depth.
TEST_F(FrameGraphAllocations, SSAODeinterleaveAddsTheLayersAndTheirPasses) {
    const Alloc depthLayers{"ao.depthLayers", W, H, Format::R32F, kPx * 4};
    const Alloc raw{"ao.raw", W, H, Format::R16F, kPx * 2}, rawHalf{"ao.raw", W / 2, H / 2, Format::R16F, kPx / 2};
    const Alloc layers{"ao.layers", W, H, Format::R16F, kPx * 2};
    const Alloc layersHalf{"ao.layers", 52, 32, Format::R16F, std::size_t(52) * 32 * 2};   // 50 x 30 rounded up
    AOSettings s{.method = AOMethod::SSAO};
    s.set("deinterleave", 1.0f);
    expectExactly(s, plus(gbuffer(), {depthLayers, layers, raw}),
                  {"gbuffer", "ssao.deinterleave", "ssao", "ssao.reinterleave", "composite"});
    s.halfResolution = true;
    expectExactly(s, plus(gbuffer(), {depthLayers, layersHalf, rawHalf}),
                  {"gbuffer", "ssao.deinterleave", "ssao", "ssao.reinterleave", "composite"});
    s.halfResolution = false;
    s.set("deinterleave", 2.0f);
    expectExactly(s, plus(gbuffer(), {layers, raw}), {"gbuffer", "ssao", "ssao.reinterleave", "composite"});
}

TEST_F(FrameGraphAllocations, SwitchingAtRunTimeRebuildsToTheNewExactSet) {
    const auto ssaoBlur = plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2},
                                           {"ao.blurH", W, H, Format::RG16F, kPx * 4}});
    expectExactly({.method = AOMethod::SSAO, .blur = true}, ssaoBlur, {"gbuffer", "ssao", "blur.h", "composite"});
    expectExactly({.method = AOMethod::None}, gbuffer(), {"gbuffer", "composite"});
    expectExactly({.method = AOMethod::HAAOFar, .fp32 = true},
                  plus(gbuffer(Format::RGBA32F), {{"haao.coarse", 25, 15, Format::RGBA32F, 25 * 15 * 16},
                                                  {"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "haao.coarse", "haao", "composite"});
    // Parameters that need no rebuild keep the same set.
    expectExactly({.method = AOMethod::HAAOFar, .samples = 64, .radius = 3.0f, .fp32 = true},
                  plus(gbuffer(Format::RGBA32F), {{"haao.coarse", 25, 15, Format::RGBA32F, 25 * 15 * 16},
                                                  {"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "haao.coarse", "haao", "composite"});
    expectExactly({.method = AOMethod::SSAO, .blur = true}, ssaoBlur, {"gbuffer", "ssao", "blur.h", "composite"});
    // A new viewport size rebuilds too (the frame target is remade at the new size).
    (*rig_)->resize(40, 20);
    (*rig_)->render({.method = AOMethod::SSAO});
    std::size_t graphBytes = 0;
    for (const auto& a : (*rig_)->ao().allocations()) {
        EXPECT_EQ(a.width, 40u) << a.name;
        EXPECT_EQ(a.height, 20u) << a.name;
        graphBytes += a.bytes;
    }
    EXPECT_EQ(graphBytes, std::size_t(40) * 20 * (8 + 4 + 4 + 4 + 2));
    EXPECT_EQ((*rig_)->device().stats().textureBytes, baseBytes_ - std::size_t(W) * H * 4 + 40 * 20 * 4 + graphBytes);
    // Destroying the renderer frees everything it made: only the test's frame is left.
    (*rig_)->destroyAO();
    EXPECT_EQ((*rig_)->device().stats().textureBytes, std::size_t(40) * 20 * 4);
}

// Temporal accumulation adds the G-buffer's motion vectors, the pass's output and the
// history the renderer keeps across frames (two RGBA32F textures, ping-pong).
std::vector<Alloc> temporalTargets(std::uint32_t w, std::uint32_t h) {
    const std::size_t px = std::size_t(w) * h;
    return {{"ao.temporal", w, h, Format::R16F, px * 2},
            {"ao.history0", w, h, Format::RGBA32F, px * 16},
            {"ao.history1", w, h, Format::RGBA32F, px * 16}};
}
const Alloc kMotion{"gbuffer.motion", W, H, Format::RGBA16F, kPx * 8};

TEST_F(FrameGraphAllocations, TemporalAddsMotionVectorsAndTheHistory) {
    expectExactly({.method = AOMethod::SSAO, .temporal = true},
                  plus(plus(gbuffer(), {kMotion, {"ao.raw", W, H, Format::R16F, kPx * 2}}), temporalTargets(W, H)),
                  {"gbuffer", "ssao", "temporal", "composite"});
    // At half resolution the history follows the AO buffer; the motion vectors stay full size.
    const std::uint32_t w = W / 2, h = H / 2;
    expectExactly({.method = AOMethod::SSAO, .temporal = true, .halfResolution = true},
                  plus(plus(gbuffer(), {kMotion, {"ao.raw", w, h, Format::R16F, std::size_t(w) * h * 2}}), temporalTargets(w, h)),
                  {"gbuffer", "ssao", "temporal", "composite"});
    // Off again: no motion target, no history left on the device.
    expectExactly({.method = AOMethod::SSAO, .temporal = false}, plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "composite"});
}

TEST_F(FrameGraphAllocations, DenoiseAddsTwoLevelsThatShareATargetWithTheRaw) {
    // Fused (the default), the composite does the second level: no denoise.2, no ao.denoised
    // until a reader asks for the AO buffer.
    expectExactly({.method = AOMethod::SSAO, .denoise = true},
                  plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}, {"ao.denoise1", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "denoise.1", "composite"});
    EXPECT_TRUE((*rig_)->ao().occlusionTexture().valid());
    EXPECT_EQ(actual((*rig_)->ao().allocations()),
              plus(gbuffer(), {{"ao.raw", W, H, Format::R16F, kPx * 2}, {"ao.denoise1", W, H, Format::R16F, kPx * 2},
                               {"ao.denoised", W, H, Format::R16F, kPx * 2}}));
    // Unfused: ao.raw (ssao .. denoise.1) and ao.denoised (denoise.2 on) never live at once.
    (*rig_)->ao().setFusedPasses(false);
    expectExactly({.method = AOMethod::SSAO, .denoise = true},
                  plus(gbuffer(), {{"ao.raw+ao.denoised", W, H, Format::R16F, kPx * 2},
                                   {"ao.denoise1", W, H, Format::R16F, kPx * 2}}),
                  {"gbuffer", "ssao", "denoise.1", "denoise.2", "composite"});
}

TEST_F(FrameGraphAllocations, BlurTemporalAndDenoiseTogether) {
    // Each stage reads the one before it; two R16F textures serve four AO buffers, the
    // blur's RG16F pairs one of their own (and no pass samples the texture it renders to:
    // the fixture checks validation). The blur is not the last stage: blur.v stays a pass;
    // the composite does the denoise's second level.
    expectExactly({.method = AOMethod::HAAONear, .blur = true, .denoise = true, .temporal = true},
                  plus(plus(gbuffer(), {kMotion,
                                        {"ao.raw+ao.blurred+ao.denoise1", W, H, Format::R16F, kPx * 2},
                                        {"ao.blurH", W, H, Format::RG16F, kPx * 4},
                                        {"ao.temporal", W, H, Format::R16F, kPx * 2}}),
                       {temporalTargets(W, H)[1], temporalTargets(W, H)[2]}),
                  {"gbuffer", "haao", "blur.h", "blur.v", "temporal", "denoise.1", "composite"});
}

TEST_F(FrameGraphAllocations, TheMethodsDefaultDecidesWhenUnset) {
    for (const TechniqueInfo& t : techniques()) {
        SCOPED_TRACE(std::string(t.name));
        const AOSettings s{.method = t.method};
        EXPECT_EQ(s.denoiseOn(), t.module.denoisedByDefault);
        EXPECT_EQ(s.temporalOn(), t.module.denoisedByDefault);
        EXPECT_TRUE((AOSettings{.method = t.method, .denoise = true, .temporal = true}.temporalOn()));
        EXPECT_FALSE((AOSettings{.method = t.method, .denoise = false, .temporal = false}.denoiseOn()));
        // Switching either rebuilds; setting the default explicitly does not.
        EXPECT_TRUE((AOSettings{.method = t.method, .temporal = !s.temporalOn()}.needsRebuild(s)));
        EXPECT_TRUE((AOSettings{.method = t.method, .denoise = !s.denoiseOn()}.needsRebuild(s)));
        EXPECT_FALSE((AOSettings{.method = t.method, .denoise = s.denoiseOn(), .temporal = s.temporalOn()}.needsRebuild(s)));
    }
    EXPECT_FALSE((AOSettings{.method = AOMethod::None, .denoise = true, .temporal = true}.temporalOn()))
        << "no AO, nothing to accumulate";
}

// --- CFrameGraph on its own ---------------------------------------------------------

class FrameGraphUnit : public ::testing::Test {
protected:
    void SetUp() override {
        registerBuiltinBackends();
        backend_ = render::createBackend("null", {.width = 16, .height = 16});
        frame_ = dev().createTexture({.width = 16, .height = 16, .bind = render::Bind::RenderTarget | render::Bind::ShaderResource,
                                      .label = "frame"});
        frameRtv_ = dev().createRenderTargetView({.texture = frame_});
    }
    void TearDown() override {
        dev().destroyRenderTargetView(frameRtv_);
        dev().destroyTexture(frame_);
        EXPECT_EQ(dev().validation().count(), 0u);
    }
    render::CRenderDevice& dev() { return *backend_.device; }
    static FGTextureDesc desc(const char* name, Format f = Format::R16F) { return {name, 16, 16, f}; }
    std::vector<std::string> names(const CFrameGraph& g) {
        std::vector<std::string> n;
        for (auto& a : g.allocations()) n.push_back(a.name);
        std::sort(n.begin(), n.end());
        return n;
    }

    render::BackendInstance backend_;
    render::TextureHandle frame_;
    render::RenderTargetViewHandle frameRtv_;
};

TEST_F(FrameGraphUnit, PassNobodyReadsIsCulledAndItsTargetNotAllocated) {
    CFrameGraph g(dev());
    auto out = g.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
    FGResource a, unused;
    std::vector<std::string> ran;
    g.addPass("a", [&](FGBuilder& b) { a = b.create(desc("a")); }, [&](FGContext&) { ran.push_back("a"); });
    g.addPass("orphan", [&](FGBuilder& b) { b.read(a); unused = b.create(desc("unused")); },
              [&](FGContext&) { ran.push_back("orphan"); });
    g.addPass("final", [&](FGBuilder& b) { b.read(a); b.write(out); }, [&](FGContext&) { ran.push_back("final"); });
    g.markOutput(out);
    g.compile();
    EXPECT_EQ(g.executedPasses(), (std::vector<std::string>{"a", "final"}));
    EXPECT_EQ(names(g), (std::vector<std::string>{"a"}));
    EXPECT_FALSE(g.alive(unused));
    EXPECT_FALSE(g.texture(unused).valid());
    EXPECT_TRUE(g.alive(a));
    g.execute(dev().context());
    EXPECT_EQ(ran, (std::vector<std::string>{"a", "final"}));
    // A chain that leads only into a culled pass is culled too.
    CFrameGraph g2(dev());
    auto out2 = g2.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
    FGResource x, y;
    g2.addPass("x", [&](FGBuilder& b) { x = b.create(desc("x")); }, [](FGContext&) {});
    g2.addPass("y", [&](FGBuilder& b) { b.read(x); y = b.create(desc("y")); }, [](FGContext&) {});
    g2.addPass("final", [&](FGBuilder& b) { b.write(out2); }, [](FGContext&) {});
    g2.markOutput(out2);
    g2.compile();
    EXPECT_EQ(g2.executedPasses(), (std::vector<std::string>{"final"}));
    EXPECT_TRUE(g2.allocations().empty());
    EXPECT_EQ(g2.allocatedBytes(), 0u);
}

TEST_F(FrameGraphUnit, DisjointLifetimesWithEqualDescriptionsShareOneAllocation) {
    const std::size_t before = dev().stats().textureBytes;
    CFrameGraph g(dev());
    auto out = g.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
    FGResource t1, t2, t3;
    g.addPass("p1", [&](FGBuilder& b) { t1 = b.create(desc("t1")); }, [](FGContext&) {});
    g.addPass("p2", [&](FGBuilder& b) { b.read(t1); t2 = b.create(desc("t2")); }, [](FGContext&) {});
    g.addPass("p3", [&](FGBuilder& b) { b.read(t2); t3 = b.create(desc("t3")); }, [](FGContext&) {});
    g.addPass("p4", [&](FGBuilder& b) { b.read(t3); b.write(out); }, [](FGContext&) {});
    g.markOutput(out);
    g.compile();
    // t1 is last read by p2, t3 first written by p3: t1 and t3 alias; t2 overlaps both.
    EXPECT_EQ(names(g), (std::vector<std::string>{"t1+t3", "t2"}));
    EXPECT_EQ(g.texture(t1), g.texture(t3));
    EXPECT_NE(g.texture(t1), g.texture(t2));
    EXPECT_EQ(g.allocatedBytes(), 2u * 16 * 16 * 2);
    EXPECT_EQ(dev().stats().textureBytes, before + g.allocatedBytes());
}

TEST_F(FrameGraphUnit, DifferentDescriptionsNeverAlias) {
    CFrameGraph g(dev());
    auto out = g.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
    FGResource t1, t2, t3;
    g.addPass("p1", [&](FGBuilder& b) { t1 = b.create(desc("t1")); }, [](FGContext&) {});
    g.addPass("p2", [&](FGBuilder& b) { b.read(t1); t2 = b.create(desc("t2")); }, [](FGContext&) {});
    g.addPass("p3", [&](FGBuilder& b) { b.read(t2); t3 = b.create(desc("t3", Format::R32F)); }, [](FGContext&) {});
    g.addPass("p4", [&](FGBuilder& b) { b.read(t3); b.write(out); }, [](FGContext&) {});
    g.markOutput(out);
    g.compile();
    EXPECT_EQ(names(g), (std::vector<std::string>{"t1", "t2", "t3"}));
}

TEST_F(FrameGraphUnit, OverlappingLifetimesNeverAlias) {
    CFrameGraph g(dev());
    auto out = g.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
    FGResource t1, t2, t3;
    g.addPass("p1", [&](FGBuilder& b) { t1 = b.create(desc("t1")); }, [](FGContext&) {});
    g.addPass("p2", [&](FGBuilder& b) { b.read(t1); t2 = b.create(desc("t2")); }, [](FGContext&) {});
    // p3 still reads t1 while it creates t3: t1 is alive, t3 cannot take its texture.
    g.addPass("p3", [&](FGBuilder& b) { b.read(t1); b.read(t2); t3 = b.create(desc("t3")); }, [](FGContext&) {});
    g.addPass("p4", [&](FGBuilder& b) { b.read(t3); b.write(out); }, [](FGContext&) {});
    g.markOutput(out);
    g.compile();
    EXPECT_EQ(names(g), (std::vector<std::string>{"t1", "t2", "t3"}));
    EXPECT_NE(g.texture(t1), g.texture(t3));
    EXPECT_NE(g.texture(t2), g.texture(t3));
}

TEST_F(FrameGraphUnit, ImportedTargetsAreNeverFreedOrCounted) {
    const std::size_t before = dev().stats().textureBytes;
    {
        CFrameGraph g(dev());
        auto out = g.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
        FGResource t;
        g.addPass("p", [&](FGBuilder& b) { t = b.create(desc("t")); b.write(out); }, [](FGContext&) {});
        g.markOutput(out);
        g.compile();
        EXPECT_TRUE(g.alive(out));
        EXPECT_EQ(g.texture(out), frame_);
        EXPECT_EQ(names(g), (std::vector<std::string>{"t"})) << "the imported frame is not an allocation";
        g.clear();
        EXPECT_NE(dev().texture(frame_), nullptr) << "clear() freed the imported texture";
        EXPECT_EQ(dev().stats().textureBytes, before);
        // Build again after clear(), then let the destructor run.
        out = g.importTarget("frame", frame_, frameRtv_, {}, 16, 16);
        g.addPass("p", [&](FGBuilder& b) { t = b.create(desc("t")); b.write(out); }, [](FGContext&) {});
        g.markOutput(out);
        g.compile();
        EXPECT_EQ(dev().stats().textureBytes, before + 16 * 16 * 2);
    }
    EXPECT_NE(dev().texture(frame_), nullptr) << "the destructor freed the imported texture";
    EXPECT_EQ(dev().stats().textureBytes, before);
}

} // namespace
} // namespace rtgi::test
