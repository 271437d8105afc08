// What a backend that really draws must do behind the interface: real pixels, compile
// errors that name the file and line, instancing, depth, timers, drawing into the swap
// chain. Runs on GL (EGL and OSMesa contexts) and on Vulkan, with the same shader text.
#include <array>
#include <cstring>
#include <optional>

#include "BackendFixture.h"
#include "LoggedErrorCheck.h"
#include "core/Log.h"
#include "gl/GLBackend.h"

namespace rtgi::test {
namespace {
using namespace render;

// The parameter: a GL context provider ("egl", "osmesa"), or "vulkan".
class RealBackend : public ::testing::TestWithParam<std::string> {
protected:
    void SetUp() override {
        registerBuiltinBackends();
        try {
            if (GetParam() == "vulkan") backend_ = createBackend("vulkan", {.width = 32, .height = 32});
            else backend_ = createBackend("gl", {.width = 32, .height = 32, .specific = gl::GLOptions{.context = GetParam()}});
        } catch (const Error& e) {
            RTGI_SKIP_MISSING() << GetParam() << " unavailable here: " << e.what();
        }
        sink_ = std::make_unique<ScopedLogSink>([this](LogLevel l, std::string_view m) {
            if (l == LogLevel::Error) errors_ += std::string(m) + "\n";
        });
    }
    void TearDown() override { sink_.reset(); }
    CRenderDevice& dev() { return *backend_.device; }
    CRenderContext& ctx() { return dev().context(); }

    struct Target { TextureHandle color, depth; RenderTargetViewHandle rtv; DepthStencilViewHandle dsv; };
    Target makeTarget(std::uint32_t w, std::uint32_t h) {
        Target t;
        t.color = dev().createTexture({.width = w, .height = h, .bind = Bind::RenderTarget | Bind::ShaderResource});
        t.depth = dev().createTexture({.width = w, .height = h, .format = Format::Depth32F, .bind = Bind::DepthStencil});
        t.rtv = dev().createRenderTargetView({.texture = t.color});
        t.dsv = dev().createDepthStencilView({.texture = t.depth});
        return t;
    }
    std::array<std::uint8_t, 4> pixel(TextureHandle t, std::uint32_t x, std::uint32_t y) {
        std::vector<std::byte> px;
        EXPECT_TRUE(ctx().readPixels(t, px, ReadFormat::RGBA8, {x, y, 1, 1}));
        std::array<std::uint8_t, 4> p{};
        std::memcpy(p.data(), px.data(), 4);
        return p;
    }

    BackendInstance backend_;
    std::unique_ptr<ScopedLogSink> sink_;
    std::string errors_;
};

const char* kVS = R"(#version 450 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 instanceOffsetColor;   // xy offset, z depth, w grey
flat out float grey;
void main() {
    grey = instanceOffsetColor.w;
    gl_Position = vec4(position.xy * 0.5 + instanceOffsetColor.xy, instanceOffsetColor.z, 1.0);
}
)";
const char* kFS = R"(#version 450 core
flat in float grey;
out vec4 fragColor;
void main() { fragColor = vec4(grey, grey, grey, 1.0); }
)";

ProgramDesc program() {
    return {.vertexSource = kVS, .fragmentSource = kFS, .vertexName = "inst.vert", .fragmentName = "inst.frag"};
}

PipelineDesc pipeline(ProgramHandle p) {
    PipelineDesc d{.program = p};
    d.layout.attributes[0] = {VertexFormat::Float3, 0, 0, 0};
    d.layout.attributes[1] = {VertexFormat::Float4, 1, 0, 1};
    d.layout.buffers[0] = {12, false};
    d.layout.buffers[1] = {16, true};
    d.raster.cull = CullMode::None;
    return d;
}

TEST_P(RealBackend, CompileErrorNamesFileAndLine) {
    // The validation error, and on GL the compiler's own message through KHR_debug as a line
    // of its own (Vulkan's shaderc has no such channel: its message is in the validation error).
    std::optional<ExpectLoggedErrors> expected;
    if (GetParam() == "vulkan") expected.emplace(std::initializer_list<std::string>{"RTGI-V-PROGRAM-COMPILE"});
    else expected.emplace(std::initializer_list<std::string>{"RTGI-V-PROGRAM-COMPILE", "undefinedThing"});
    std::string log;
    ScopedLogSink capture([&](LogLevel, std::string_view m) { log += m; });
    ProgramDesc d = program();
    d.fragmentSource = "#version 450 core\nout vec4 c;\nvoid main() { c = undefinedThing; }\n";
    d.fragmentName = "broken.frag";
    EXPECT_FALSE(dev().createProgram(d));
    EXPECT_EQ(dev().validation().last(), ValidationError::ProgramCompile);
    EXPECT_NE(log.find("broken.frag:3:"), std::string::npos) << log;
    EXPECT_NE(log.find("RTGI-V-PROGRAM-COMPILE"), std::string::npos) << log;
}

TEST_P(RealBackend, InstancedQuadsWithDepthTest) {
    auto t = makeTarget(32, 32);
    auto p = dev().createProgram(program());
    ASSERT_TRUE(p) << errors_;
    auto pipe = dev().createPipeline(pipeline(p));
    // A quad as two triangles (strip-free), indexed with 16-bit indices.
    const float quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const std::uint16_t idx[] = {0, 1, 2, 0, 2, 3};
    // Instance 0 is a decoy skipped by firstInstance = 1. Instance 1: left, near, grey
    // 0.25. Instance 2: overlapping, further, white: hidden where instance 1 is.
    const float inst[] = {0, 0, -0.9f, 0.0f, -0.25f, 0, 0.1f, 0.25f, 0.25f, 0, 0.5f, 1.0f};
    auto vb = dev().createBuffer({.size = sizeof quad, .initialData = quad});
    auto ib = dev().createBuffer({.size = sizeof idx, .bind = Bind::Index, .initialData = idx});
    auto ivb = dev().createBuffer({.size = sizeof inst, .initialData = inst});
    ctx().beginRenderPass({.colors = {{.view = t.rtv, .load = LoadAction::Clear, .clear = {1, 0, 0, 1}}},
                           .depth = {.view = t.dsv, .load = LoadAction::Clear, .clearDepth = 1.0f}});
    ctx().setPipeline(pipe);
    ctx().setVertexBuffer(0, vb);
    ctx().setVertexBuffer(1, ivb);
    ctx().setIndexBuffer(ib, IndexType::UInt16);
    ctx().drawIndexed(6, 0, 0, 2, 1);
    ctx().endRenderPass();
    EXPECT_EQ(dev().validation().count(), 0u) << errors_;
    // Row 16 is inside every quad's rows (y in [-0.5, 0.5]). x = 4 is only instance 1 (covers x in [-0.75,0.25]).
    EXPECT_EQ(pixel(t.color, 4, 16)[0], 64);
    // x = 14 (ndc -0.09) both overlap: the nearer grey wins.
    EXPECT_EQ(pixel(t.color, 14, 16)[0], 64);
    // x = 26 (ndc 0.66) only instance 2: white.
    EXPECT_EQ(pixel(t.color, 26, 16)[0], 255);
    // Corner: clear colour; red channel 255, green 0.
    auto corner = pixel(t.color, 0, 31);
    EXPECT_EQ(corner[0], 255);
    EXPECT_EQ(corner[1], 0);
    EXPECT_TRUE(errors_.empty()) << errors_;
}

TEST_P(RealBackend, TimerMeasuresDraw) {
    auto t = makeTarget(64, 64);
    auto p = dev().createProgram(program());
    auto pipe = dev().createPipeline(pipeline(p));
    const float quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0};
    const float inst[] = {0, 0, 0, 1};
    auto vb = dev().createBuffer({.size = sizeof quad, .initialData = quad});
    auto ivb = dev().createBuffer({.size = sizeof inst, .initialData = inst});
    auto q = dev().createTimerQuery();
    ctx().beginRenderPass({.colors = {{.view = t.rtv}}, .depth = {.view = t.dsv}});
    ctx().setPipeline(pipe);
    ctx().setVertexBuffer(0, vb);
    ctx().setVertexBuffer(1, ivb);
    ctx().beginTimer(q);
    ctx().draw(3);
    ctx().endTimer(q);
    ctx().endRenderPass();
    auto ms = ctx().timerMilliseconds(q, true);
    ASSERT_TRUE(ms);
    EXPECT_GT(*ms, 0.0);
    EXPECT_LT(*ms, 10000.0);
    EXPECT_TRUE(errors_.empty()) << errors_;
}

TEST_P(RealBackend, DepthReadsBackAsFloat) {
    ExpectLoggedErrors expected{"RTGI-V-READBACK-FORMAT"};
    auto t = makeTarget(8, 8);
    ctx().beginRenderPass({.colors = {{.view = t.rtv}}, .depth = {.view = t.dsv, .load = LoadAction::Clear, .clearDepth = 0.375f}});
    ctx().endRenderPass();
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readPixels(t.depth, px, ReadFormat::R32F));
    float d = 0;
    std::memcpy(&d, px.data() + 4 * 9, 4);
    EXPECT_FLOAT_EQ(d, 0.375f);
    EXPECT_FALSE(ctx().readPixels(t.depth, px, ReadFormat::RGBA8));
    EXPECT_EQ(dev().validation().last(), ValidationError::ReadbackFormat);
}

TEST_P(RealBackend, CopyTextureCopiesPixels) {
    auto a = makeTarget(8, 8);
    auto b = makeTarget(8, 8);
    ctx().beginRenderPass({.colors = {{.view = a.rtv, .load = LoadAction::Clear, .clear = {0, 1, 0, 1}}}});
    ctx().endRenderPass();
    ctx().beginRenderPass({.colors = {{.view = b.rtv, .load = LoadAction::Clear, .clear = {0, 0, 1, 1}}}});
    ctx().endRenderPass();
    ctx().copyTexture(b.color, a.color);
    auto p = pixel(b.color, 3, 3);
    EXPECT_EQ(p[1], 255);
    EXPECT_EQ(p[2], 0);
    EXPECT_TRUE(errors_.empty()) << errors_;
}

// A quad over the top half of the swap chain (clip-space y > 0) reads back in rows
// 0 .. height/2 - 1: the swap chain's readback is top row first, drawn or blitted.
TEST_P(RealBackend, SwapChainDrawInTopHalfIsRowZero) {
    auto p = dev().createProgram(program());
    ASSERT_TRUE(p) << errors_;
    PipelineDesc d = pipeline(p);
    d.depth.test = Toggle::Off;
    auto pipe = dev().createPipeline(d);
    // The shader halves positions and adds the instance offset: x in [-1, 1], y in [0, 1].
    const float quad[] = {-2, -1, 0, 2, -1, 0, 2, 1, 0, -2, -1, 0, 2, 1, 0, -2, 1, 0};
    const float inst[] = {0, 0.5f, 0, 1};
    auto vb = dev().createBuffer({.size = sizeof quad, .initialData = quad});
    auto ivb = dev().createBuffer({.size = sizeof inst, .initialData = inst});
    const SwapChainHandle sc = dev().swapChain();
    ctx().beginFrame(sc);
    ctx().beginRenderPass({.colors = {{.swapChain = sc, .load = LoadAction::Clear, .clear = {0, 0, 0, 1}}}});
    ctx().setPipeline(pipe);
    ctx().setVertexBuffer(0, vb);
    ctx().setVertexBuffer(1, ivb);
    ctx().draw(6);
    ctx().endRenderPass();
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readSwapChain(sc, px));
    const SwapChainRecord size = dev().swapChainSize(sc);
    auto red = [&](std::uint32_t y) { return std::uint8_t(px[(std::size_t(y) * size.width + 5) * 4]); };
    EXPECT_EQ(red(0), 255) << "row 0 is the top, where the quad is";
    EXPECT_EQ(red(size.height / 2 - 1), 255);
    EXPECT_EQ(red(size.height / 2), 0);
    EXPECT_EQ(red(size.height - 1), 0);
    ctx().present(sc);
    EXPECT_TRUE(errors_.empty()) << errors_;
}

// A band of the target, x from band.x to band.y in clip space, filled with a colour; both
// from the uniform block at slot 1 (not 0: a backend that maps slots to its own bindings
// must keep them apart), the band's corners made from gl_VertexID.
const char* kBandVS = R"(#version 450 core
layout(std140, binding = 1) uniform Band { vec4 color; vec4 band; };
void main() {
    const vec2 corner[6] = vec2[](vec2(0, -1), vec2(1, -1), vec2(1, 1), vec2(0, -1), vec2(1, 1), vec2(0, 1));
    vec2 c = corner[gl_VertexID];
    gl_Position = vec4(mix(band.x, band.y, c.x), c.y, 0.0, 1.0);
}
)";
const char* kBandFS = R"(#version 450 core
layout(std140, binding = 1) uniform Band { vec4 color; vec4 band; };
out vec4 fragColor;
void main() { fragColor = color; }
)";

// Uniforms updated and rebound between draws of one pass: each draw sees its own.
TEST_P(RealBackend, DrawsInOnePassSeeTheUniformsOfTheirOwnTime) {
    auto t = makeTarget(30, 8);
    auto p = dev().createProgram({.vertexSource = kBandVS, .fragmentSource = kBandFS, .vertexName = "band.vert",
                                  .fragmentName = "band.frag"});
    ASSERT_TRUE(p) << errors_;
    PipelineDesc d{.program = p};
    d.raster.cull = CullMode::None;
    d.depth.test = Toggle::Off;
    auto pipe = dev().createPipeline(d);
    const float red[8] = {1, 0, 0, 1, -1, -1.0f / 3, 0, 0}, green[8] = {0, 1, 0, 1, -1.0f / 3, 1.0f / 3, 0, 0},
                blue[8] = {0, 0, 1, 1, 1.0f / 3, 1, 0, 0};
    auto a = dev().createBuffer({.size = sizeof red, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .initialData = red});
    auto b = dev().createBuffer({.size = sizeof blue, .bind = Bind::Uniform, .initialData = blue});
    ctx().beginRenderPass({.colors = {{.view = t.rtv, .load = LoadAction::Clear, .clear = {0, 0, 0, 1}}}});
    ctx().setPipeline(pipe);
    ctx().setUniformBuffer(1, a);
    ctx().draw(6);
    ctx().updateBuffer(a, green, sizeof green);   // inside the pass, between two draws
    ctx().draw(6);
    ctx().setUniformBuffer(1, b);
    ctx().draw(6);
    ctx().endRenderPass();
    EXPECT_EQ(dev().validation().count(), 0u) << errors_;
    EXPECT_EQ(pixel(t.color, 4, 4), (std::array<std::uint8_t, 4>{255, 0, 0, 255})) << "the first draw saw the update";
    EXPECT_EQ(pixel(t.color, 15, 4), (std::array<std::uint8_t, 4>{0, 255, 0, 255}));
    EXPECT_EQ(pixel(t.color, 25, 4), (std::array<std::uint8_t, 4>{0, 0, 255, 255}));
    EXPECT_TRUE(errors_.empty()) << errors_;
}

// A texture's first row of data is its top: sampled at v = 1 and drawn at the top (row 0 of
// the readback) by a pass that maps v to clip-space y. Texture slot 2, uniform slot 0 beside it.
TEST_P(RealBackend, ASampledTextureKeepsItsRowOrder) {
    const char* vs = R"(#version 450 core
out vec2 uv;
void main() {
    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);
    uv = p * 0.5 + 0.5;
    gl_Position = vec4(p, 0.0, 1.0);
}
)";
    const char* fs = R"(#version 450 core
layout(std140, binding = 0) uniform Scale { vec4 scale; };
layout(binding = 2) uniform sampler2D image;
in vec2 uv;
out vec4 fragColor;
void main() { fragColor = texture(image, uv) * scale; }
)";
    auto p = dev().createProgram({.vertexSource = vs, .fragmentSource = fs, .vertexName = "cover.vert", .fragmentName = "sample.frag"});
    ASSERT_TRUE(p) << errors_;
    PipelineDesc d{.program = p};
    d.raster.cull = CullMode::None;
    d.depth.test = Toggle::Off;
    auto pipe = dev().createPipeline(d);
    // 2x4, top row first: two red rows over two blue ones.
    std::uint8_t texels[2 * 4 * 4];
    for (int i = 0; i < 8; ++i) {
        const bool top = i < 4;
        const std::uint8_t texel[4] = {std::uint8_t(top ? 255 : 0), 0, std::uint8_t(top ? 0 : 255), 255};
        std::memcpy(texels + 4 * i, texel, 4);
    }
    auto image = dev().createTexture({.width = 2, .height = 4, .initialData = texels});
    auto srv = dev().createShaderResourceView({.texture = image});
    auto nearest = dev().createSampler({.minFilter = Filter::Nearest, .magFilter = Filter::Nearest,
                                        .addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge});
    const float one[4] = {1, 1, 1, 1};
    auto scale = dev().createBuffer({.size = sizeof one, .bind = Bind::Uniform, .initialData = one});
    auto t = makeTarget(8, 8);
    ctx().beginRenderPass({.colors = {{.view = t.rtv, .load = LoadAction::Clear}}});
    ctx().setPipeline(pipe);
    ctx().setUniformBuffer(0, scale);
    ctx().setShaderResource(2, srv, nearest);
    ctx().draw(3);
    ctx().endRenderPass();
    ctx().setShaderResource(2, {});
    EXPECT_EQ(pixel(t.color, 3, 0), (std::array<std::uint8_t, 4>{255, 0, 0, 255})) << "row 0 is the texture's top";
    EXPECT_EQ(pixel(t.color, 3, 7), (std::array<std::uint8_t, 4>{0, 0, 255, 255}));
    EXPECT_TRUE(errors_.empty()) << errors_;
}

// Each generated level is the 2:1 average of the one above, rows still top first.
TEST_P(RealBackend, GeneratedMipsAverageTheLevelAbove) {
    // 4x4: the top two rows white, the bottom two black.
    std::uint8_t texels[4 * 4 * 4];
    for (int i = 0; i < 16; ++i) std::memset(texels + 4 * i, i < 8 ? 255 : 0, 4);
    auto t = dev().createTexture({.width = 4, .height = 4, .mipLevels = kFullMipChain, .initialData = texels});
    ctx().generateMips(t);
    std::vector<std::byte> px;
    ASSERT_TRUE(ctx().readPixels(t, px, ReadFormat::RGBA8, {}, 1));
    ASSERT_EQ(px.size(), 2u * 2 * 4);
    EXPECT_EQ(int(px[0]), 255) << "level 1's top row";
    EXPECT_EQ(int(px[2 * 4]), 0) << "level 1's bottom row";
    ASSERT_TRUE(ctx().readPixels(t, px, ReadFormat::RGBA8, {}, 2));
    EXPECT_NEAR(int(px[0]), 128, 1) << "level 2, one texel: the mean";
    EXPECT_TRUE(errors_.empty()) << errors_;
}

INSTANTIATE_TEST_SUITE_P(Devices, RealBackend, ::testing::Values("egl", "osmesa", "vulkan"), backendName);

} // namespace
} // namespace rtgi::test
