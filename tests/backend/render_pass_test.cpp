// Render passes, the swap chain and row order, on every registered backend. Nothing here
// draws (no shader source): clears, uploads, copies, blits and readbacks are what every
// backend, the null one included, carries out for real.
#include <array>
#include <cstring>

#include "BackendFixture.h"
#include "LoggedErrorCheck.h"

namespace rtgi::test {
namespace {
using namespace render;

using RenderPass = BackendTest;

// width x height RGBA8, top row first: the top half red, the bottom half blue, and each
// row's green channel its row number, so a flipped or shifted readback shows which.
std::vector<std::uint8_t> topRedBottomBlue(std::uint32_t width, std::uint32_t height) {
    std::vector<std::uint8_t> px(std::size_t(width) * height * 4);
    for (std::uint32_t y = 0; y < height; ++y)
        for (std::uint32_t x = 0; x < width; ++x) {
            std::uint8_t* p = &px[(std::size_t(y) * width + x) * 4];
            const bool top = y < height / 2;
            p[0] = top ? 255 : 0;
            p[1] = std::uint8_t(y);
            p[2] = top ? 0 : 255;
            p[3] = 255;
        }
    return px;
}

std::array<std::uint8_t, 4> at(const std::vector<std::byte>& px, std::uint32_t width, std::uint32_t x, std::uint32_t y) {
    std::array<std::uint8_t, 4> p{};
    std::memcpy(p.data(), px.data() + (std::size_t(y) * width + x) * 4, 4);
    return p;
}

TEST_P(RenderPass, DrawsAndViewportsNeedAPass) {
    ExpectLoggedErrors expected{"RTGI-V-PASS-REQUIRED"};
    ctx().draw(3);
    EXPECT_EQ(last(), ValidationError::PassRequired);
    ctx().drawIndexed(3);
    EXPECT_EQ(last(), ValidationError::PassRequired);
    ctx().setViewport({});
    EXPECT_EQ(last(), ValidationError::PassRequired);
}

TEST_P(RenderPass, PassesDoNotNestAndTransfersStayOutside) {
    ExpectLoggedErrors expected{"RTGI-V-PASS-NESTING", "RTGI-V-TRANSFER-IN-PASS"};
    auto t = dev().createTexture({.width = 4, .height = 4, .bind = Bind::RenderTarget | Bind::ShaderResource});
    auto u = dev().createTexture({.width = 4, .height = 4});
    auto rtv = dev().createRenderTargetView({.texture = t});
    ctx().endRenderPass();
    EXPECT_EQ(last(), ValidationError::PassNesting);
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    ASSERT_TRUE(ctx().insideRenderPass());
    const std::size_t before = dev().validation().count();
    ctx().beginRenderPass({.colors = {{.view = rtv}}});
    std::vector<std::byte> px;
    EXPECT_FALSE(ctx().readPixels(t, px));
    ctx().copyTexture(u, t);
    ctx().generateMips(t);
    EXPECT_EQ(dev().validation().count(ValidationError::PassNesting), 2u);
    EXPECT_EQ(dev().validation().count(ValidationError::TransferInPass), 3u);
    EXPECT_EQ(dev().validation().count(), before + 4);
    ctx().endRenderPass();
    EXPECT_FALSE(ctx().insideRenderPass());
    EXPECT_TRUE(ctx().readPixels(t, px));
}

TEST_P(RenderPass, LoadActionsClearOrKeep) {
    auto t = dev().createTexture({.width = 4, .height = 2, .format = Format::RGBA8, .bind = Bind::RenderTarget | Bind::ShaderResource});
    auto v = dev().createRenderTargetView({.texture = t});
    auto readFirst = [&] {
        std::vector<std::byte> px;
        EXPECT_TRUE(ctx().readPixels(t, px));
        return at(px, 4, 3, 1);
    };
    ctx().beginRenderPass({.colors = {{.view = v, .load = LoadAction::Clear, .clear = {1, 0, 0, 1}}}});
    ctx().endRenderPass();
    EXPECT_EQ(readFirst(), (std::array<std::uint8_t, 4>{255, 0, 0, 255}));
    ctx().beginRenderPass({.colors = {{.view = v, .load = LoadAction::Load}}});
    ctx().endRenderPass();
    EXPECT_EQ(readFirst(), (std::array<std::uint8_t, 4>{255, 0, 0, 255})) << "a Load pass keeps the contents";
    ctx().beginRenderPass({.colors = {{.view = v, .load = LoadAction::Clear, .clear = {0, 0, 1, 0}}}});
    ctx().endRenderPass();
    EXPECT_EQ(readFirst(), (std::array<std::uint8_t, 4>{0, 0, 255, 0}));
    EXPECT_EQ(dev().validation().count(), 0u);
}

TEST_P(RenderPass, UploadedRowZeroReadsBackAsRowZero) {
    const std::uint32_t w = 4, h = 6;
    const auto rows = topRedBottomBlue(w, h);
    auto t = dev().createTexture({.width = w, .height = h, .format = Format::RGBA8, .initialData = rows.data()});
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readPixels(t, px));
    ASSERT_EQ(px.size(), rows.size());
    EXPECT_EQ(std::memcmp(px.data(), rows.data(), rows.size()), 0) << "readback differs from the upload";
    EXPECT_EQ(at(px, w, 0, 0)[0], 255) << "row 0 is the top row";
    // A rectangle's y counts from the top too.
    ASSERT_TRUE(ctx().readPixels(t, px, ReadFormat::RGBA8, {1, 4, 2, 1}));
    EXPECT_EQ(at(px, 2, 0, 0), (std::array<std::uint8_t, 4>{0, 4, 255, 255}));
    // updateTexture has the same order as initial data.
    auto u = dev().createTexture({.width = w, .height = h, .format = Format::RGBA8});
    ctx().updateTexture(u, rows.data());
    ASSERT_TRUE(ctx().readPixels(u, px));
    EXPECT_EQ(std::memcmp(px.data(), rows.data(), rows.size()), 0) << "updateTexture flipped the rows";
    EXPECT_EQ(dev().validation().count(), 0u);
}

TEST_P(RenderPass, SwapChainOnlyInsideAFrame) {
    ExpectLoggedErrors expected{"RTGI-V-FRAME-STATE", "RTGI-V-PASS-SWAPCHAIN-MIXED", "RTGI-V-HANDLE-NULL"};
    const SwapChainHandle sc = dev().swapChain();
    std::vector<std::byte> px;
    EXPECT_FALSE(ctx().readSwapChain(sc, px));
    EXPECT_EQ(last(), ValidationError::FrameState);
    ctx().present(sc);
    EXPECT_EQ(last(), ValidationError::FrameState);
    ctx().beginRenderPass({.colors = {{.swapChain = sc}}});
    EXPECT_EQ(last(), ValidationError::FrameState);
    EXPECT_FALSE(ctx().insideRenderPass());
    ctx().beginFrame({});
    EXPECT_EQ(last(), ValidationError::HandleNull);

    ctx().beginFrame(sc);
    ctx().beginFrame(sc);
    EXPECT_EQ(last(), ValidationError::FrameState);
    auto d = dev().createTexture({.width = 64, .height = 64, .format = Format::Depth32F, .bind = Bind::DepthStencil});
    auto dsv = dev().createDepthStencilView({.texture = d});
    ctx().beginRenderPass({.colors = {{.swapChain = sc}}, .depth = {.view = dsv}});
    EXPECT_EQ(last(), ValidationError::PassSwapChainMixed);
    EXPECT_FALSE(ctx().insideRenderPass());
    ctx().present(sc);
    EXPECT_FALSE(ctx().insideFrame());
}

TEST_P(RenderPass, SwapChainClearReadsBack) {
    const SwapChainHandle sc = dev().swapChain();
    const SwapChainRecord size = dev().swapChainSize(sc);
    ASSERT_EQ(size.width, 64u);
    ASSERT_EQ(size.height, 64u);
    ctx().beginFrame(sc);
    ctx().beginRenderPass({.colors = {{.swapChain = sc, .load = LoadAction::Clear, .clear = {0, 1, 0, 1}}}});
    ctx().endRenderPass();
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readSwapChain(sc, px));
    ASSERT_EQ(px.size(), 64u * 64 * 4);
    EXPECT_EQ(at(px, 64, 0, 0), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
    EXPECT_EQ(at(px, 64, 63, 63), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
    ctx().present(sc);
    EXPECT_EQ(dev().validation().count(), 0u);
}

TEST_P(RenderPass, SwapChainReadbackIsTopRowFirst) {
    const SwapChainHandle sc = dev().swapChain();
    const auto rows = topRedBottomBlue(64, 64);
    auto t = dev().createTexture({.width = 64, .height = 64, .format = Format::RGBA8, .initialData = rows.data()});
    ctx().beginFrame(sc);
    ctx().blitToSwapChain(sc, t);
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readSwapChain(sc, px));
    EXPECT_EQ(at(px, 64, 10, 0), (std::array<std::uint8_t, 4>{255, 0, 0, 255})) << "row 0 is the top (red) half";
    EXPECT_EQ(at(px, 64, 10, 63), (std::array<std::uint8_t, 4>{0, 63, 255, 255})) << "the last row is the bottom";
    ctx().present(sc);
    EXPECT_EQ(dev().validation().count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(EveryBackend, RenderPass,
                         ::testing::ValuesIn(std::vector<std::string>(kBuiltinBackendNames.begin(),
                                                                      kBuiltinBackendNames.end())),
                         backendName);

} // namespace
} // namespace rtgi::test
