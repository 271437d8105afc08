// Interface conformance: every registered backend gives the same validation error ids
// for the same mistakes, and the same results for the same correct calls. Each test
// names the errors it provokes (ExpectLoggedErrors); any other error line fails it.
// No shader text here: programs come from the fixture, per backend (BackendShaders.h).
#include <cstring>

#include "BackendFixture.h"
#include "LoggedErrorCheck.h"
#include "core/Log.h"

namespace rtgi::test {
namespace {
using namespace render;

PipelineDesc simplePipeline(ProgramHandle p) {
    PipelineDesc d{.program = p};
    d.layout.attributes[0] = {VertexFormat::Float2, 0, 0, 0};
    d.layout.buffers[0] = {8, false};
    d.raster.cull = CullMode::None;
    d.depth.test = Toggle::Off;
    return d;
}

using Conformance = BackendTest;

TEST_P(Conformance, NullHandleIsReportedNotCrashed) {
    ExpectLoggedErrors expected{"RTGI-V-HANDLE-NULL"};
    dev().destroyTexture({});
    EXPECT_EQ(last(), ValidationError::HandleNull);
    ctx().beginRenderPass({.colors = {{.view = RenderTargetViewHandle{}}}});
    EXPECT_EQ(last(), ValidationError::HandleNull);
    EXPECT_FALSE(ctx().insideRenderPass());
}

TEST_P(Conformance, StaleHandleAfterDestroy) {
    ExpectLoggedErrors expected{"RTGI-V-HANDLE-STALE"};
    auto t = dev().createTexture({.width = 4, .height = 4});
    ASSERT_TRUE(t);
    dev().destroyTexture(t);
    dev().destroyTexture(t);
    EXPECT_EQ(last(), ValidationError::HandleStale);
    // The slot is reused with a new generation: the old handle still names nothing.
    auto t2 = dev().createTexture({.width = 4, .height = 4});
    ASSERT_TRUE(t2);
    EXPECT_EQ(t.slot(), t2.slot());
    EXPECT_NE(t.id, t2.id);
    EXPECT_EQ(dev().texture(t), nullptr);
    EXPECT_NE(dev().texture(t2), nullptr);
    dev().destroyTexture(t2);
}

TEST_P(Conformance, ForgedHandleIsStale) {
    ExpectLoggedErrors expected{"RTGI-V-HANDLE-STALE"};
    dev().destroyBuffer(BufferHandle::make(4000, 77));
    EXPECT_EQ(last(), ValidationError::HandleStale);
    dev().destroyBuffer(BufferHandle{0xFFFFFFFFu});
    EXPECT_EQ(last(), ValidationError::HandleStale);
}

TEST_P(Conformance, WrongViewTypeForFormat) {
    ExpectLoggedErrors expected{"RTGI-V-VIEW-FORMAT-MISMATCH", "RTGI-V-TEXTURE-BIND-FORMAT"};
    auto depth = dev().createTexture({.width = 8, .height = 8, .format = Format::Depth32F,
                                      .bind = Bind::DepthStencil | Bind::ShaderResource});
    ASSERT_TRUE(depth);
    EXPECT_FALSE(dev().createRenderTargetView({.texture = depth}));
    EXPECT_EQ(last(), ValidationError::ViewFormatMismatch);
    auto color = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget});
    ASSERT_TRUE(color);
    EXPECT_FALSE(dev().createDepthStencilView({.texture = color}));
    EXPECT_EQ(last(), ValidationError::ViewFormatMismatch);
    EXPECT_FALSE(dev().createTexture({.width = 8, .height = 8, .format = Format::R32F, .bind = Bind::DepthStencil}));
    EXPECT_EQ(last(), ValidationError::TextureBindFormat);
    EXPECT_FALSE(dev().createTexture({.width = 8, .height = 8, .format = Format::Depth32F, .bind = Bind::RenderTarget}));
    EXPECT_EQ(last(), ValidationError::TextureBindFormat);
}

TEST_P(Conformance, ViewNeedsBindFlag) {
    ExpectLoggedErrors expected{"RTGI-V-TEXTURE-BIND-MISSING"};
    auto t = dev().createTexture({.width = 8, .height = 8});   // ShaderResource only
    EXPECT_FALSE(dev().createRenderTargetView({.texture = t}));
    EXPECT_EQ(last(), ValidationError::TextureBindMissing);
    EXPECT_TRUE(dev().createShaderResourceView({.texture = t}));
}

TEST_P(Conformance, TextureWithLiveViewsIsNotDestroyed) {
    ExpectLoggedErrors expected{"RTGI-V-TEXTURE-HAS-VIEWS"};
    auto t = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget});
    auto v = dev().createRenderTargetView({.texture = t});
    ASSERT_TRUE(v);
    dev().destroyTexture(t);
    EXPECT_EQ(last(), ValidationError::TextureHasViews);
    EXPECT_NE(dev().texture(t), nullptr);
    dev().destroyRenderTargetView(v);
    dev().destroyTexture(t);
    EXPECT_EQ(dev().texture(t), nullptr);
}

TEST_P(Conformance, BadTextureDescriptions) {
    ExpectLoggedErrors expected{"RTGI-V-TEXTURE-SIZE", "RTGI-V-TEXTURE-MIP-LEVELS", "RTGI-V-BUFFER-SIZE-ZERO"};
    EXPECT_FALSE(dev().createTexture({.width = 0, .height = 4}));
    EXPECT_EQ(last(), ValidationError::TextureSize);
    EXPECT_FALSE(dev().createTexture({.width = 1u << 20, .height = 4}));
    EXPECT_EQ(last(), ValidationError::TextureSize);
    EXPECT_FALSE(dev().createTexture({.width = 4, .height = 4, .mipLevels = 4}));
    EXPECT_EQ(last(), ValidationError::TextureMipLevels);
    EXPECT_FALSE(dev().createBuffer({.size = 0}));
    EXPECT_EQ(last(), ValidationError::BufferSizeZero);
}

TEST_P(Conformance, DrawWithoutPipelineOrTarget) {
    ExpectLoggedErrors expected{"RTGI-V-DRAW-NO-PIPELINE", "RTGI-V-DRAW-NO-TARGET", "RTGI-V-PASS-REQUIRED"};
    auto color = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget});
    auto rtv = dev().createRenderTargetView({.texture = color});
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    ctx().draw(3);
    EXPECT_EQ(last(), ValidationError::DrawNoPipeline);
    ctx().endRenderPass();
    auto program = dev().createProgram(programDesc(TestProgram::SolidColor));
    ASSERT_TRUE(program) << id(last());
    auto pipeline = dev().createPipeline(simplePipeline(program));
    ASSERT_TRUE(pipeline);
    ctx().setPipeline(pipeline);
    ctx().beginRenderPass({});
    EXPECT_EQ(last(), ValidationError::DrawNoTarget);
    EXPECT_FALSE(ctx().insideRenderPass());
    ctx().draw(3);   // the pass did not begin
    EXPECT_EQ(last(), ValidationError::PassRequired);
}

TEST_P(Conformance, DrawChecksVertexBuffersAndRanges) {
    ExpectLoggedErrors expected{"RTGI-V-DRAW-VERTEX-BUFFER-MISSING",
                                "RTGI-V-DRAW-RANGE",
                                "RTGI-V-DRAW-INDEX-BUFFER-MISSING",
                                "RTGI-V-BUFFER-BIND-MISSING",
                                "RTGI-V-HANDLE-STALE"};
    auto color = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget});
    auto rtv = dev().createRenderTargetView({.texture = color});
    auto program = dev().createProgram(programDesc(TestProgram::SolidColor));
    auto pipeline = dev().createPipeline(simplePipeline(program));
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    ctx().setPipeline(pipeline);
    ctx().draw(3);
    EXPECT_EQ(last(), ValidationError::DrawVertexBufferMissing);
    const float tri[6] = {-1, -1, 1, -1, 0, 1};
    auto vb = dev().createBuffer({.size = sizeof tri, .initialData = tri});
    ctx().setVertexBuffer(0, vb);
    ctx().draw(4);   // one vertex past the end
    EXPECT_EQ(last(), ValidationError::DrawRange);
    ctx().drawIndexed(3);
    EXPECT_EQ(last(), ValidationError::DrawIndexBufferMissing);
    const std::uint32_t idx[3] = {0, 1, 2};
    auto ib = dev().createBuffer({.size = sizeof idx, .bind = Bind::Index, .initialData = idx});
    ctx().setIndexBuffer(ib);
    ctx().drawIndexed(6);
    EXPECT_EQ(last(), ValidationError::DrawRange);
    ctx().setIndexBuffer(vb);
    ctx().drawIndexed(3);
    EXPECT_EQ(last(), ValidationError::BufferBindMissing);
    // A resource destroyed while bound fails the next draw instead of drawing garbage.
    dev().destroyBuffer(vb);
    ctx().draw(3);
    EXPECT_EQ(last(), ValidationError::HandleStale);
    ctx().endRenderPass();
}

TEST_P(Conformance, TargetsMustMatchInSize) {
    ExpectLoggedErrors expected{"RTGI-V-TARGET-SIZE-MISMATCH", "RTGI-V-TARGET-SAME-TWICE"};
    auto a = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget});
    auto b = dev().createTexture({.width = 16, .height = 8, .bind = Bind::RenderTarget});
    auto va = dev().createRenderTargetView({.texture = a});
    auto vb = dev().createRenderTargetView({.texture = b});
    ctx().beginRenderPass({.colors = {{.view = va}, {.view = vb}}});
    EXPECT_EQ(last(), ValidationError::TargetSizeMismatch);
    ctx().beginRenderPass({.colors = {{.view = va}, {.view = va}}});
    EXPECT_EQ(last(), ValidationError::TargetSameTwice);
    EXPECT_FALSE(ctx().insideRenderPass());
}

TEST_P(Conformance, SlotsOutOfRange) {
    ExpectLoggedErrors expected{"RTGI-V-SLOT-RANGE"};
    ctx().setShaderResource(kMaxTextureSlots, {});
    EXPECT_EQ(last(), ValidationError::SlotRange);
    ctx().setUniformBuffer(kMaxUniformSlots, {});
    EXPECT_EQ(last(), ValidationError::SlotRange);
    ctx().setVertexBuffer(kMaxVertexBuffers, {});
    EXPECT_EQ(last(), ValidationError::SlotRange);
}

TEST_P(Conformance, PipelineLayoutIsChecked) {
    ExpectLoggedErrors expected{"RTGI-V-PIPELINE-LAYOUT", "RTGI-V-PIPELINE-PROGRAM-MISSING"};
    auto program = dev().createProgram(programDesc(TestProgram::SolidColor));
    PipelineDesc d = simplePipeline(program);
    d.layout.buffers[0].stride = 4;   // a Float2 does not fit
    EXPECT_FALSE(dev().createPipeline(d));
    EXPECT_EQ(last(), ValidationError::PipelineLayout);
    EXPECT_FALSE(dev().createPipeline({}));
    EXPECT_EQ(last(), ValidationError::PipelineProgramMissing);
}

TEST_P(Conformance, ClearAndReadBack) {
    ExpectLoggedErrors expected{"RTGI-V-READBACK-RANGE"};
    auto t = dev().createTexture({.width = 4, .height = 2, .format = Format::RGBA32F,
                                  .bind = Bind::RenderTarget | Bind::ShaderResource});
    auto v = dev().createRenderTargetView({.texture = t});
    ctx().beginRenderPass({.colors = {{.view = v, .load = LoadAction::Clear, .clear = {0.25f, 0.5f, 0.75f, 1.0f}}}});
    ctx().endRenderPass();
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readPixels(t, px, ReadFormat::RGBA32F));
    ASSERT_EQ(px.size(), 4u * 2 * 16);
    float f[4];
    std::memcpy(f, px.data() + 16 * 5, 16);
    EXPECT_FLOAT_EQ(f[0], 0.25f);
    EXPECT_FLOAT_EQ(f[1], 0.5f);
    EXPECT_FLOAT_EQ(f[2], 0.75f);
    EXPECT_FALSE(ctx().readPixels(t, px, ReadFormat::RGBA8, {3, 0, 2, 1}));
    EXPECT_EQ(last(), ValidationError::ReadbackRange);
}

TEST_P(Conformance, CopyNeedsMatchingTextures) {
    ExpectLoggedErrors expected{"RTGI-V-COPY-MISMATCH", "RTGI-V-COPY-SAME-TEXTURE"};
    auto a = dev().createTexture({.width = 8, .height = 8});
    auto b = dev().createTexture({.width = 8, .height = 8, .format = Format::R8});
    ctx().copyTexture(a, b);
    EXPECT_EQ(last(), ValidationError::CopyMismatch);
    ctx().copyTexture(a, a);
    EXPECT_EQ(last(), ValidationError::CopySameTexture);
}

TEST_P(Conformance, SampledTextureMayNotBeTheTarget) {
    ExpectLoggedErrors expected{"RTGI-V-DRAW-FEEDBACK-LOOP"};
    auto t = dev().createTexture({.width = 8, .height = 8, .bind = Bind::RenderTarget | Bind::ShaderResource});
    auto rtv = dev().createRenderTargetView({.texture = t});
    auto srv = dev().createShaderResourceView({.texture = t});
    auto pipeline = dev().createPipeline(simplePipeline(dev().createProgram(programDesc(TestProgram::SolidColor))));
    const float tri[6] = {-1, -1, 1, -1, 0, 1};
    auto vb = dev().createBuffer({.size = sizeof tri, .initialData = tri});
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    ctx().setPipeline(pipeline);
    ctx().setVertexBuffer(0, vb);
    ctx().setShaderResource(0, srv);
    ctx().draw(3);
    ctx().endRenderPass();
    EXPECT_EQ(last(), ValidationError::DrawFeedbackLoop);
    EXPECT_EQ(dev().validation().count(ValidationError::DrawFeedbackLoop), 1u);
    ctx().setShaderResource(0, {});
}

TEST_P(Conformance, UpdatesStayInsideTheResource) {
    ExpectLoggedErrors expected{"RTGI-V-TEXTURE-UPDATE-MIP", "RTGI-V-BUFFER-RANGE"};
    auto t = dev().createTexture({.width = 4, .height = 4});
    const std::uint8_t px[64] = {};
    ctx().updateTexture(t, px, 1);
    EXPECT_EQ(last(), ValidationError::TextureUpdateMip);
    auto b = dev().createBuffer({.size = 16});
    ctx().updateBuffer(b, px, 17);
    EXPECT_EQ(last(), ValidationError::BufferRange);
}

TEST_P(Conformance, EnumValuesOutsideTheirEnumAreRefused) {
    ExpectLoggedErrors expected{"RTGI-V-SAMPLER-FILTER", "RTGI-V-SAMPLER-ADDRESS", "RTGI-V-PIPELINE-STATE"};
    EXPECT_FALSE(dev().createSampler({.magFilter = Filter::Count}));
    EXPECT_EQ(last(), ValidationError::SamplerFilter);
    EXPECT_FALSE(dev().createSampler({.addressU = AddressMode::Count}));
    EXPECT_EQ(last(), ValidationError::SamplerAddress);
    auto program = dev().createProgram(programDesc(TestProgram::SolidColor));
    PipelineDesc d = simplePipeline(program);
    d.topology = Topology::Count;
    EXPECT_FALSE(dev().createPipeline(d));
    EXPECT_EQ(last(), ValidationError::PipelineState);
    EXPECT_EQ(dev().stats().samplers, 0u);
    EXPECT_EQ(dev().stats().pipelines, 0u);
}

TEST_P(Conformance, BindFlagsOfTheOtherKindAreRefused) {
    ExpectLoggedErrors expected{"RTGI-V-BUFFER-BIND-INVALID", "RTGI-V-TEXTURE-BIND-INVALID"};
    EXPECT_FALSE(dev().createBuffer({.size = 16, .bind = Bind::Vertex | Bind::RenderTarget}));
    EXPECT_EQ(last(), ValidationError::BufferBindInvalid);
    EXPECT_FALSE(dev().createTexture({.width = 4, .height = 4, .bind = Bind::ShaderResource | Bind::Uniform}));
    EXPECT_EQ(last(), ValidationError::TextureBindInvalid);
}

TEST_P(Conformance, TimerQueryStates) {
    ExpectLoggedErrors expected{"RTGI-V-TIMER-NOT-RUNNING", "RTGI-V-TIMER-NOT-ENDED", "RTGI-V-TIMER-NESTED"};
    auto q = dev().createTimerQuery();
    ASSERT_TRUE(q);
    ctx().endTimer(q);
    EXPECT_EQ(last(), ValidationError::TimerNotRunning);
    EXPECT_FALSE(ctx().timerMilliseconds(q));
    EXPECT_EQ(last(), ValidationError::TimerNotEnded);
    auto q2 = dev().createTimerQuery();
    ctx().beginTimer(q);
    ctx().beginTimer(q2);
    EXPECT_EQ(last(), ValidationError::TimerNested);
    ctx().endTimer(q);
    auto ms = ctx().timerMilliseconds(q, true);
    ASSERT_TRUE(ms);
    EXPECT_GE(*ms, 0.0);
}

TEST_P(Conformance, CountsWhatItHolds) {
    const auto before = dev().stats();
    auto t = dev().createTexture({.width = 64, .height = 32, .format = Format::RGBA16F});
    auto m = dev().createTexture({.width = 4, .height = 4, .mipLevels = kFullMipChain});
    auto b = dev().createBuffer({.size = 1000});
    auto s = dev().stats();
    EXPECT_EQ(s.textures, before.textures + 2);
    EXPECT_EQ(s.textureBytes, before.textureBytes + 64 * 32 * 8 + (16 + 4 + 1) * 4);
    EXPECT_EQ(s.buffers, before.buffers + 1);
    EXPECT_EQ(s.bufferBytes, before.bufferBytes + 1000);
    dev().destroyTexture(t);
    dev().destroyTexture(m);
    dev().destroyBuffer(b);
    EXPECT_EQ(dev().stats().textureBytes, before.textureBytes);
}

TEST_P(Conformance, FullPoolGivesInvalidHandle) {
    ExpectLoggedErrors expected{"RTGI-V-POOL-EXHAUSTED"};
    std::vector<SamplerHandle> samplers;
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    for (int i = 0; i < 5000; ++i) {
        auto s = dev().createSampler({});
        if (!s) break;
        samplers.push_back(s);
    }
    EXPECT_EQ(samplers.size(), 4096u);
    EXPECT_EQ(last(), ValidationError::PoolExhausted);
    for (auto s : samplers) dev().destroySampler(s);
    EXPECT_TRUE(dev().createSampler({}));
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, Conformance,
                         ::testing::ValuesIn(std::vector<std::string>(kBuiltinBackendNames.begin(),
                                                                      kBuiltinBackendNames.end())),
                         backendName);

} // namespace
} // namespace rtgi::test
