// CFBO, the off-screen target an entity carries: it owns its textures and views (and
// frees them), knows its camera, and an entity drawn through it leaves a texture that a
// later pass reads.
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

// An entity carries its FBO and that FBO's camera; the AO frame draws the entity's scene
// through them into the FBO, and a second pass (a full-screen copy, image.frag) reads the
// FBO's texture into the renderer's frame. The frame then is the FBO's picture: a lit red
// box on the background.
TEST(CFBO, EntityRendersThroughItsFBOIntoATextureAnotherPassReads) {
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
    boxScene.root().addChild("box").addEntity({.mesh = rig.mesh(makeBox({1, 1, 1})), .material = red, .fbo = fbo});
    boxScene.lights().push_back({.name = "key", .position = {2, 3, 4}, .range = 50.0f});
    boxScene.update(0.0);

    // The pass that draws off screen: every entity that carries an FBO, through it.
    rig.ao().setSettings({.method = ao::AOMethod::None});
    std::size_t drawn = 0;
    for (const DrawItem& item : boxScene.collect(Pass::Geometry)) {
        ASSERT_TRUE(item.entity->fbo);
        CFBO& target = *item.entity->fbo;
        rig.ao().render(ctx, boxScene, *target.camera(), target.viewport(), {target.colour(0), target.renderTarget(0)}, 0.0);
        ++drawn;
    }
    ASSERT_EQ(drawn, 1u);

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
