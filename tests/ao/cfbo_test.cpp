// CFBO, an off-screen target: it owns its textures and views (and frees them), knows its
// camera, clears or keeps what its targets hold as asked (read back from a real target), and
// a scene drawn through it leaves a texture that a later pass reads.
#include <gtest/gtest.h>

#include "AOTestCases.h"
#include "DeviceCounts.h"
#include "render/CShaderSource.h"
#include "scene/CFBO.h"
#include "slots.glsl"

namespace rtgi::test {
namespace {
using namespace rtgi::render;

TEST(CFBO, OwnsItsTexturesViewsAndDepthAndFreesThemAll) {
    TestRenderer made("null", 8, 8);
    RTGI_REQUIRE_RENDERER(made);
    CRenderDevice& dev = made->device();
    const DeviceCounts before = DeviceCounts::of(dev);
    CCamera camera;
    {
        CFBO fbo(dev, {.width = 32, .height = 16, .colour = {Format::RGBA8, Format::R16F}, .depth = true, .label = "mirror"});
        fbo.setCamera(&camera);
        EXPECT_EQ(fbo.colourCount(), 2u);
        for (std::size_t i = 0; i < 2; ++i) {
            EXPECT_TRUE(fbo.colour(i).valid());
            EXPECT_TRUE(fbo.renderTarget(i).valid());
            EXPECT_TRUE(fbo.shaderResource(i).valid());
            ASSERT_NE(dev.texture(fbo.colour(i)), nullptr);
            EXPECT_EQ(dev.texture(fbo.colour(i))->width, 32u);
        }
        EXPECT_EQ(dev.texture(fbo.colour(1))->format, Format::R16F);
        ASSERT_TRUE(fbo.depthStencil().valid());
        EXPECT_EQ(dev.texture(fbo.depth())->format, Format::Depth32F);
        const CViewport vp = fbo.viewport();
        EXPECT_EQ(vp.camera, &camera);
        EXPECT_EQ(vp.width, 32u);
        EXPECT_EQ(vp.height, 16u);
        EXPECT_EQ(dev.stats().textures, before.stats.textures + 3);
        EXPECT_EQ(dev.stats().views, before.stats.views + 5);   // 2 RTV, 2 SRV, 1 DSV
        fbo.beginPass(made->context(), ClearColor{0, 0, 0, 1});
        made->context().endRenderPass();
        fbo.resize(8, 4);
        EXPECT_EQ(dev.texture(fbo.colour(0))->width, 8u);
        EXPECT_EQ(dev.stats().textures, before.stats.textures + 3) << "resize leaves the old textures behind";
    }
    EXPECT_EQ(DeviceCounts::of(dev), before) << "the FBO left resources behind";
    EXPECT_EQ(dev.validation().count(), 0u);
}

// What CFBO::pass() asks for, read back from a real target: a pass with a colour clears
// every colour target and the depth buffer (to the depth given), a pass without keeps them,
// and the depth buffer is attached, so a farther quad drawn later stays hidden.
class CFBOPass : public ::testing::Test {
protected:
    void SetUp() override {
        made_ = std::make_unique<TestRenderer>("gl", 8, 8);
        RTGI_REQUIRE_RENDERER(*made_);
        dev_ = &(*made_)->device();
        ctx_ = &(*made_)->context();
        program_ = dev_->createProgram(
            {.vertexSource = "#version 450 core\n"
                             "layout(location = 0) in vec3 position;\n"
                             "void main() { gl_Position = vec4(position, 1.0); }\n",
             .fragmentSource = "#version 450 core\n"
                               "layout(std140, binding = 0) uniform Params { vec4 color; };\n"
                               "layout(location = 0) out vec4 first;\n"
                               "layout(location = 1) out vec4 second;\n"
                               "void main() { first = color; second = color.bgra; }\n",
             .vertexName = "quad.vert",
             .fragmentName = "quad.frag",
             .label = "test.quad"});
        PipelineDesc p{.program = program_, .label = "test.quad"};
        p.layout.attributes[0] = {VertexFormat::Float3, 0, 0, 0};
        p.layout.buffers[0] = {12, false};
        p.raster.cull = CullMode::None;
        pipeline_ = dev_->createPipeline(p);
        colour_ = dev_->createBuffer({.size = 16, .bind = Bind::Uniform});
        ASSERT_TRUE(pipeline_.valid());
    }
    void TearDown() override {
        if (!dev_) return;
        for (BufferHandle b : quads_) dev_->destroyBuffer(b);
        dev_->destroyBuffer(colour_);
        dev_->destroyPipeline(pipeline_);
        dev_->destroyProgram(program_);
        EXPECT_EQ(dev_->validation().count(), 0u);
    }
    // A full-screen triangle at NDC depth z (window depth (z + 1) / 2), depth-tested.
    void drawAt(float z, glm::vec4 colour) {
        const float tri[9] = {-1, -1, z, 3, -1, z, -1, 3, z};
        quads_.push_back(dev_->createBuffer({.size = sizeof tri, .initialData = tri}));
        ctx_->updateBuffer(colour_, &colour, sizeof colour);
        ctx_->setPipeline(pipeline_);
        ctx_->setUniformBuffer(0, colour_);
        ctx_->setVertexBuffer(0, quads_.back());
        ctx_->draw(3);
    }
    // Every pixel of a colour target, as 0-255 RGBA; fails the test unless all are one colour.
    glm::ivec4 uniformColour(const CFBO& fbo, std::size_t target) {
        const CImage image = readRGBA8Image(*dev_, fbo.colour(target));
        EXPECT_EQ(image.pixels.size(), std::size_t(fbo.width() * fbo.height() * 4));
        const glm::ivec4 first(image.pixels[0], image.pixels[1], image.pixels[2], image.pixels[3]);
        for (std::size_t i = 0; i < image.pixels.size(); i += 4)
            if (glm::ivec4(image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], image.pixels[i + 3]) != first) {
                ADD_FAILURE() << "target " << target << ": pixel " << i / 4 << " differs from pixel 0";
                break;
            }
        return first;
    }

    std::unique_ptr<TestRenderer> made_;
    CRenderDevice* dev_ = nullptr;
    CRenderContext* ctx_ = nullptr;
    ProgramHandle program_;
    PipelineHandle pipeline_;
    BufferHandle colour_;
    std::vector<BufferHandle> quads_;
};

const glm::ivec4 kRed(255, 0, 0, 255), kBlue(0, 0, 255, 255), kYellow(255, 255, 0, 255);

TEST_F(CFBOPass, AColourClearsEveryTargetAndNoneKeepsThem) {
    CFBO fbo(*dev_, {.width = 16, .height = 8, .colour = {Format::RGBA8, Format::RGBA8}, .depth = true, .label = "pass"});
    fbo.beginPass(*ctx_, ClearColor{1, 0, 0, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kRed);
    EXPECT_EQ(uniformColour(fbo, 1), kRed);
    fbo.beginPass(*ctx_);   // kept, not cleared
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kRed);
    fbo.beginPass(*ctx_, ClearColor{0, 0, 1, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kBlue) << "the pass did not clear the first target";
    EXPECT_EQ(uniformColour(fbo, 1), kBlue) << "the pass did not clear the second target";
    // Both targets are drawn: the shader writes blue-green-red-alpha into the second.
    fbo.beginPass(*ctx_);
    drawAt(0.0f, {1, 1, 0, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kYellow);
    EXPECT_EQ(uniformColour(fbo, 1), glm::ivec4(0, 255, 255, 255));
}

TEST_F(CFBOPass, ItsDepthBufferIsClearedToTheDepthGivenAndKeptBetweenPasses) {
    CFBO fbo(*dev_, {.width = 8, .height = 8, .depth = true, .label = "pass"});
    // Cleared to depth 0.6: a quad at window depth 0.75 is behind it, one at 0.5 in front.
    fbo.beginPass(*ctx_, ClearColor{0, 0, 1, 1}, 0.6f);
    drawAt(0.5f, {1, 0, 0, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kBlue) << "a quad behind the cleared depth was drawn";
    fbo.beginPass(*ctx_);
    drawAt(0.0f, {1, 0, 0, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kRed) << "a quad in front of the cleared depth was not drawn";
    // The next pass keeps the red quad's depth (0.5): a farther one stays hidden.
    fbo.beginPass(*ctx_);
    drawAt(0.2f, {1, 1, 0, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kRed) << "the depth the last pass left was not kept";
}

TEST_F(CFBOPass, WithoutDepthTheLastQuadDrawnWins) {
    CFBO fbo(*dev_, {.width = 8, .height = 8, .depth = false, .label = "pass"});
    EXPECT_FALSE(fbo.depthStencil().valid());
    fbo.beginPass(*ctx_, ClearColor{0, 0, 1, 1});
    drawAt(-0.5f, {1, 0, 0, 1});
    drawAt(0.5f, {1, 1, 0, 1});
    ctx_->endRenderPass();
    EXPECT_EQ(uniformColour(fbo, 0), kYellow);
}

// The AO frame draws a scene through an FBO's camera into the FBO, and a second pass (a
// full-screen copy, image.frag) reads the FBO's texture into the renderer's frame. The
// frame then is the FBO's picture: a lit red box on the background.
TEST(CFBO, ASceneDrawnThroughItIsATextureAnotherPassReads) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    CRenderDevice& dev = rig.device();
    CRenderContext& ctx = rig.context();

    CCamera boxCamera;
    boxCamera.setPerspective(glm::radians(60.0f), 0.1f, 100.0f);
    boxCamera.lookAt({0.0f, 0.0f, 3.0f}, {0.0f, 0.0f, 0.0f});
    auto fbo = std::make_shared<CFBO>(dev, FBODesc{.width = 64, .height = 64, .label = "entity.fbo"});
    fbo->setCamera(&boxCamera);

    CDefaultSceneManager boxScene(dev);
    Material red;
    red.diffuse = {0.9f, 0.1f, 0.1f};
    boxScene.root().addChild("box").addEntity({.mesh = rig.mesh(makeBox({1, 1, 1})), .material = red});
    boxScene.lights().push_back({.name = "key", .position = {2, 3, 4}, .range = 50.0f});
    boxScene.update(0.0);

    // The pass that draws off screen, through the FBO's camera into its first target.
    rig.ao().setSettings({.method = ao::AOMethod::None});
    rig.ao().render(ctx, boxScene, *fbo->camera(), fbo->viewport(), {fbo->colour(0), fbo->renderTarget(0)}, 0.0);

    // The pass that reads it: the FBO's texture copied over the renderer's frame.
    ProgramDesc pd = loadProgramSources(rig.resources(), "fullscreen.vert", "image.frag");
    pd.label = "test.copy";
    const ProgramHandle program = dev.createProgram(pd);
    ASSERT_TRUE(program.valid());
    PipelineDesc p{.program = program, .label = "test.copy"};
    p.raster.cull = CullMode::None;
    p.depth.test = Toggle::Off;
    p.depth.write = Toggle::Off;
    const PipelineHandle pipeline = dev.createPipeline(p);
    const SamplerHandle nearest = dev.createSampler({.minFilter = Filter::Nearest, .magFilter = Filter::Nearest,
                                                     .addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge});
    rig.frame().beginPass(ctx, ClearColor{0, 0, 0, 1});
    ctx.setPipeline(pipeline);
    ctx.setShaderResource(RTGI_TEX_IMAGE, fbo->shaderResource(0), nearest);
    ctx.draw(3);
    ctx.endRenderPass();
    ctx.setShaderResource(RTGI_TEX_IMAGE, {});

    const CImage offscreen = readRGBA8Image(dev, fbo->colour(0));
    const CImage frame = rig.frameImage();
    ASSERT_EQ(frame.pixels.size(), offscreen.pixels.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < frame.pixels.size(); ++i)
        if (i % 4 != 3 && frame.pixels[i] != offscreen.pixels[i]) ++differing;
    EXPECT_EQ(differing, 0u) << "the copy pass did not read the FBO's texture";
    // The box fills the centre, red; the corner is the renderer's background.
    const std::uint8_t* centre = &frame.pixels[(32 * 64 + 32) * 4];
    EXPECT_GT(centre[0], 2 * centre[1]) << "centre " << int(centre[0]) << "," << int(centre[1]) << "," << int(centre[2]);
    EXPECT_GT(centre[0], 60);
    const std::uint8_t* corner = &frame.pixels[0];
    const ClearColor bg = rig.ao().background;
    EXPECT_NEAR(corner[2], bg.b * 255.0f, 2.0f);
    EXPECT_GT(corner[2], corner[0]) << "the corner should show the blue-grey background";

    dev.destroySampler(nearest);
    dev.destroyPipeline(pipeline);
    dev.destroyProgram(program);
    EXPECT_EQ(dev.validation().count(), 0u);
}

} // namespace
} // namespace rtgi::test
