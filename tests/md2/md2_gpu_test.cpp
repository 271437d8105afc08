// MD2 on the GPU: the vertex shader's interpolation against the CPU reference
// (interpolateMd2), the G-buffer through both animation paths, and golden renders of the
// assimp test models at two times.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "Md2Models.h"
#include "Readback.h"
#include "TestRenderer.h"
#include "model/ModelFactory.h"
#include "scene/CAnimatedMesh.h"
#include "scene/SceneFraming.h"
#include "Writers.h"
#include "model/CMd2Model.h"
#include "render/CShaderSource.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"
#include "scene/SceneConstants.h"

namespace rtgi::test {
namespace {

// Renders the debug shader (md2_debug.vert/.frag): one point per render vertex at pixel
// (i % W, i / W), target 0 = interpolated object-space position, target 1 = normal.
struct DebugReadback {
    explicit DebugReadback(COffscreenRenderer& rig) : rig_(rig) {
        render::ProgramDesc d = render::loadProgramSources(rig.resources(), "md2_debug.vert", "md2_debug.frag");
        program_ = rig.device().createProgram(d);
        render::PipelineDesc p{.program = program_, .layout = animatedMeshLayout(), .topology = render::Topology::Points,
                               .label = "md2.debug"};
        p.raster.cull = render::CullMode::None;
        p.depth.test = render::Toggle::Off;
        p.depth.write = render::Toggle::Off;
        pipeline_ = rig.device().createPipeline(p);
        frame_ = rig.device().createBuffer({.size = sizeof(FrameConstants), .usage = render::BufferUsage::Dynamic,
                                         .bind = render::Bind::Uniform, .label = "md2.debug.frame"});
        object_ = rig.device().createBuffer({.size = sizeof(ObjectConstants), .usage = render::BufferUsage::Dynamic,
                                          .bind = render::Bind::Uniform, .label = "md2.debug.object"});
        instance_ = rig.device().createBuffer({.size = sizeof(Md2Instance), .usage = render::BufferUsage::Dynamic,
                                            .bind = render::Bind::Vertex, .label = "md2.debug.instance"});
    }
    ~DebugReadback() {
        auto& d = rig_.device();
        for (auto v : rtvs_) d.destroyRenderTargetView(v);
        for (auto t : targets_) d.destroyTexture(t);
        for (auto b : {frame_, object_, instance_}) d.destroyBuffer(b);
        d.destroyPipeline(pipeline_);
        d.destroyProgram(program_);
    }
    bool ok() const { return program_.valid() && pipeline_.valid(); }

    void run(const CAnimatedMesh& mesh, AnimationSample s, std::vector<glm::vec3>& pos, std::vector<glm::vec3>& nrm) {
        auto& ctx = rig_.context();
        const std::uint32_t n = mesh.vertexCount(), w = 64, h = (n + w - 1) / w;
        if (targets_.empty() || h != h_) {
            for (auto v : rtvs_) rig_.device().destroyRenderTargetView(v);
            for (auto t : targets_) rig_.device().destroyTexture(t);
            targets_.clear();
            rtvs_.clear();
            for (int i = 0; i < 2; ++i) {
                targets_.push_back(rig_.device().createTexture({.width = w, .height = h, .format = render::Format::RGBA32F,
                                                             .bind = render::Bind::RenderTarget | render::Bind::ShaderResource,
                                                             .label = "md2.debug.target"}));
                rtvs_.push_back(rig_.device().createRenderTargetView({.texture = targets_.back()}));
            }
            h_ = h;
        }
        FrameConstants f;
        f.viewport = {float(w), float(h), 1.0f / float(w), 1.0f / float(h)};
        ObjectConstants o;
        o.flags = glm::ivec4(0, int(mesh.sourceVertexCount()), 0, 0);
        Md2Instance inst;
        inst.frames = glm::vec4(float(s.frameA), float(s.frameB), s.blend, 0.0f);
        ctx.updateBuffer(frame_, &f, sizeof f);
        ctx.updateBuffer(object_, &o, sizeof o);
        ctx.updateBuffer(instance_, &inst, sizeof inst);
        ctx.beginRenderPass({.colors = {{.view = rtvs_[0], .load = render::LoadAction::Clear, .clear = {NAN, NAN, NAN, 0}},
                                        {.view = rtvs_[1], .load = render::LoadAction::Clear, .clear = {NAN, NAN, NAN, 0}}}});
        ctx.setPipeline(pipeline_);
        ctx.setUniformBuffer(Slot::FrameBlock, frame_);
        ctx.setUniformBuffer(Slot::ObjectBlock, object_);
        mesh.bind(ctx, {});
        ctx.setShaderResource(0, {});
        ctx.setVertexBuffer(1, instance_);
        ctx.draw(n, 0, 1);
        ctx.endRenderPass();
        for (int i = 0; i < 2; ++i) {
            std::vector<float> px = readFloats(rig_.context(), targets_[std::size_t(i)], render::ReadFormat::RGBA32F);
            auto& out = i == 0 ? pos : nrm;
            out.resize(n);
            // md2_debug.vert puts vertex v at (v % w, v / w) in clip space, y up; readback
            // rows count from the top.
            for (std::uint32_t v = 0; v < n; ++v) {
                const std::size_t p = 4 * (std::size_t(h - 1 - v / w) * w + v % w);
                out[v] = {px[p], px[p + 1], px[p + 2]};
            }
        }
    }

private:
    COffscreenRenderer& rig_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle frame_, object_, instance_;
    std::vector<render::TextureHandle> targets_;
    std::vector<render::RenderTargetViewHandle> rtvs_;
    std::uint32_t h_ = 0;
};

// Every vertex: |gpu - cpu| <= 1e-5 * max(|cpu|, 1) for positions, 1e-5 for normals.
void expectMatchesCpu(DebugReadback& dbg, const CAnimatedMesh& mesh, AnimationSample s, const std::string& what) {
    std::vector<glm::vec3> gp, gn, cp, cn;
    dbg.run(mesh, s, gp, gn);
    interpolateMd2(mesh.keyframes(), s.frameA, s.frameB, s.blend, cp, cn);
    ASSERT_EQ(gp.size(), cp.size());
    int bad = 0;
    float worstP = 0, worstN = 0;
    for (std::size_t i = 0; i < cp.size(); ++i) {
        const float ep = glm::length(gp[i] - cp[i]) / std::max(glm::length(cp[i]), 1.0f);
        const float en = glm::length(gn[i] - cn[i]);
        worstP = std::max(worstP, std::isfinite(ep) ? ep : INFINITY);
        worstN = std::max(worstN, std::isfinite(en) ? en : INFINITY);
        if (!(ep <= 1e-5f) || !(en <= 1e-5f)) {
            if (++bad <= 3)
                ADD_FAILURE() << what << ": vertex " << i << " gpu (" << gp[i].x << ", " << gp[i].y << ", " << gp[i].z
                              << ") n (" << gn[i].x << ", " << gn[i].y << ", " << gn[i].z << "), cpu (" << cp[i].x << ", "
                              << cp[i].y << ", " << cp[i].z << ") n (" << cn[i].x << ", " << cn[i].y << ", " << cn[i].z << ")";
        }
    }
    EXPECT_EQ(bad, 0) << what << ": worst relative position error " << worstP << ", normal error " << worstN;
}

TEST(Md2Gpu, InterpolationMatchesCpuReference) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    for (const char* name : {"sydney.md2", "faerie.md2"}) {
        RTGI_REQUIRE_MD2_FILE(path, name);
        C3DModel model = loadModel(path);
        auto mesh = CAnimatedMesh::create(rig.device(), model, name);
        DebugReadback dbg(rig);
        ASSERT_TRUE(dbg.ok());
        for (float t : {0.0f, 0.25f, 0.5f, 1.0f}) expectMatchesCpu(dbg, *mesh, {0, 1, t}, std::string(name) + " 0->1 at " + std::to_string(t));
        // The highest frames: their texels sit in the last rows of the frame texture.
        const std::uint32_t last = mesh->frameCount() - 1;
        expectMatchesCpu(dbg, *mesh, {last - 1, last, 0.75f}, std::string(name) + " last frames");
        // A looping animation crossing from its last frame back to its first.
        AnimationState stand = mesh->play("stand", {.fps = 10});
        const AnimationSample wrap = stand.sample((double(stand.count) - 0.5) / 10.0);
        ASSERT_EQ(wrap.frameA, std::uint32_t(stand.first + stand.count - 1));
        ASSERT_EQ(wrap.frameB, std::uint32_t(stand.first));
        expectMatchesCpu(dbg, *mesh, wrap, std::string(name) + " stand last->first");
        for (float t : {0.25f, 1.0f}) expectMatchesCpu(dbg, *mesh, {wrap.frameA, wrap.frameB, t}, std::string(name) + " wrap");
    }
}

TEST(Md2Gpu, SingleFrameModel) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    C3DModel model = CMd2Model(makeMd2({.numXyz = 5, .numSt = 4, .numTris = 4, .numFrames = 1}), "one-frame.md2");
    ASSERT_EQ(model.frameCount(), 1u);
    auto mesh = CAnimatedMesh::create(rig.device(), model, "one-frame.md2");   // no skin: warning, checker
    EXPECT_TRUE(mesh->skinIsFallback());
    AnimationState s = mesh->playDefault();
    EXPECT_EQ(s.name, "stand");
    DebugReadback dbg(rig);
    ASSERT_TRUE(dbg.ok());
    for (double t : {0.0, 0.37, 12.5}) expectMatchesCpu(dbg, *mesh, s.sample(t), "single frame at " + std::to_string(t));
}

TEST(Md2Gpu, UnknownAnimationNamesModelAndChoices) {
    TestRenderer made("gl", 64, 64);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    RTGI_REQUIRE_MD2_FILE(path, "sydney.md2");
    auto mesh = CAnimatedMesh::create(rig.device(), loadModel(path), "sydney.md2");
    try {
        mesh->play("moonwalk");
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("sydney.md2"), std::string::npos) << m;
        EXPECT_NE(m.find("moonwalk"), std::string::npos) << m;
        EXPECT_NE(m.find("stand, run, attack"), std::string::npos) << m;
    }
    EXPECT_THROW(CAnimatedMesh::create(rig.device(), C3DModel{}, "static"), Error);
}

// MD2 is Z-up, the engine Y-up: characters stand on nodes turned -90 degrees about X.
const glm::quat kZUpToYUp = zUpToYUp();

// A character standing in front of the camera (it faces +X), lit, as the demo frames it.
void frameCharacter(COffscreenRenderer& rig, const CAnimatedMesh& mesh, float distance = 0.9f) {
    const Bounds b = mesh.bounds();
    const glm::vec3 centre = kZUpToYUp * ((b.min + b.max) * 0.5f);
    const glm::vec3 size = b.max - b.min;
    const float extent = std::max({size.x, size.y, size.z});
    rig.camera().setPerspective(glm::radians(50.0f), extent * 0.01f, extent * 10.0f);
    rig.camera().lookAt(centre + glm::vec3(extent * distance, extent * 0.15f, extent * 0.35f), centre);
    rig.scene().lights().push_back({.name = "key", .position = centre + glm::vec3(extent, extent * 0.8f, extent * 0.6f),
                                   .intensity = 1.0f, .range = extent * 6.0f});
    rig.scene().ambientStrength = 0.6f;
    // A floor under the feet: AO shows where the character meets it.
    MeshData floor = makePlane(extent * 3.0f, extent * 3.0f, 1);
    CSceneNode& f = rig.scene().root().addChild("floor");
    f.setTranslation({centre.x, b.min.z, centre.z});
    f.addEntity({.mesh = CMesh::create(rig.device(), floor, "floor")});
}

CSceneNode& addCharacter(COffscreenRenderer& rig, const std::shared_ptr<CAnimatedMesh>& mesh, AnimationState a,
                         const glm::vec3& at = glm::vec3(0.0f)) {
    CSceneNode& n = rig.scene().root().addChild("c" + std::to_string(rig.scene().root().children().size()));
    n.setTranslation(at);
    n.setRotation(kZUpToYUp);
    n.addEntity({.animated = mesh, .animation = std::move(a)});
    return n;
}

TEST(Md2Gpu, GpuAndCpuPathsDrawTheSameGBuffer) {
    TestRenderer made("gl", 128, 128);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    RTGI_REQUIRE_MD2_FILE(path, "sydney.md2");
    auto mesh = CAnimatedMesh::create(rig.device(), loadModel(path), "sydney.md2");
    for (int i = 0; i < 3; ++i)
        addCharacter(rig, mesh, mesh->play(i == 1 ? "run" : "stand", {.startTime = 0.1 * i}), {0, 0, float(i - 1) * 25.0f});
    frameCharacter(rig, *mesh, 2.0f);
    std::vector<float> depth[2];
    for (int p = 0; p < 2; ++p) {
        rig.scene().animationPath = p == 0 ? AnimationPath::Gpu : AnimationPath::Cpu;
        rig.render({.method = ao::AOMethod::SSAO}, 0.43);
        depth[p] = rig.depth().pixels;
    }
    ASSERT_EQ(depth[0].size(), depth[1].size());
    std::size_t covered = 0, differ = 0;
    for (std::size_t i = 0; i < depth[0].size(); ++i) {
        if (depth[0][i] > 0) ++covered;
        // Rasterisation of the same triangles from positions equal to 1e-5: edge pixels may
        // flip, interiors agree to float rounding.
        if ((depth[0][i] > 0) != (depth[1][i] > 0) || std::abs(depth[0][i] - depth[1][i]) > 1e-3f * std::max(1.0f, depth[1][i]))
            ++differ;
    }
    EXPECT_GT(covered, depth[0].size() / 50) << "the characters cover too little of the view";
    EXPECT_LE(differ, covered / 200 + 2) << differ << " of " << covered << " pixels differ between the paths";
}

// sydney.md2 and faerie.md2 at two times: each image matches its golden, and the two
// times differ (the animation moved). On Vulkan against the same goldens and tolerance; the
// suite's name names the failure output's folder.
void goldenPair(const std::string& backend, const std::string& suite, const std::string& name, const char* animation) {
    TestRenderer made(backend, 256, 256);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    RTGI_REQUIRE_MD2_FILE(path, name);
    auto mesh = CAnimatedMesh::create(rig.device(), loadModel(path), name);
    EXPECT_FALSE(mesh->skinIsFallback()) << "no skin found for " << name;
    addCharacter(rig, mesh, mesh->play(animation, {.fps = 10}));
    frameCharacter(rig, *mesh);
    const std::string stem = std::filesystem::path(name).stem().string();
    Image img[2];
    const double times[2] = {0.0, 0.25};
    for (int i = 0; i < 2; ++i) {
        rig.render({.method = ao::AOMethod::SSAO, .samples = 16, .radius = 6.0f, .strength = 1.5f, .blur = true}, times[i]);
        img[i] = toImage(rig.frameImage());
        // AO is on and reaches the character: where the G-buffer has a surface, some
        // pixels are occluded (folds of the body, where it meets the floor).
        const std::vector<float> occ = rig.occlusion().pixels;
        std::size_t occluded = 0;
        for (float o : occ) occluded += o > 0.1f;
        savePng(outputDir(suite + "." + stem) / (stem + "-ao-t" + std::to_string(i) + ".png"), toImage(rig.aoImage()));
        EXPECT_GT(occluded, occ.size() / 200) << "no visible occlusion at time " << times[i];
        const std::string golden = "md2/" + stem + "-" + animation + "-t" + std::to_string(i) + ".png";
        auto r = compareToGolden(img[i], goldenPath(golden), outputDir(suite + "." + stem), {.maxChannelDiff = 3, .maxFailingFraction = 0.002});
        EXPECT_TRUE(r.pass) << r.message;
    }
    const CompareResult d = compareImages(img[0], img[1], {.maxChannelDiff = 8, .maxFailingFraction = 0.0});
    EXPECT_GT(d.failingFraction, 0.005) << "the two times look the same: " << d.message;
}

TEST(Md2Gpu, SydneyGolden) { goldenPair("gl", "Md2Gpu", "sydney.md2", "run"); }
TEST(Md2Gpu, FaerieGolden) { goldenPair("gl", "Md2Gpu", "faerie.md2", "run"); }
TEST(Md2GpuOnVulkan, SydneyGolden) { goldenPair("vulkan", "Md2GpuOnVulkan", "sydney.md2", "run"); }
TEST(Md2GpuOnVulkan, FaerieGolden) { goldenPair("vulkan", "Md2GpuOnVulkan", "faerie.md2", "run"); }


// The G-buffer's motion vectors for an MD2 instance that both animates and moves: where a
// pixel's vector points, the last frame's depth is what the vector says this point's depth
// was (motion.z * depth). Only the last keyframe pose and transform give that; without
// them (zero motion) most pixels miss.
TEST(Md2Gpu, MotionVectorsFollowTheKeyframesAndTheTransform) {
    constexpr int kSize = 96;
    TestRenderer made("gl", kSize, kSize);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    RTGI_REQUIRE_MD2_FILE(path, "sydney.md2");
    const C3DModel model = loadModel(path);
    auto mesh = CAnimatedMesh::create(rig.device(), model, "sydney.md2");
    CSceneNode& node = rig.scene().root().addChild("sydney");
    node.addEntity({.animated = mesh, .animation = mesh->play("run", {.fps = 10})});
    const SceneFraming f = frameScene(model.bounds());
    rig.camera().setPerspective(glm::radians(50.0f), f.nearPlane, f.farPlane);
    rig.camera().lookAt(f.centre + glm::vec3(1.1f * f.extent, 0, 0), f.centre);   // MD2 is Z-up: from the side
    rig.ao().setSettings({.method = ao::AOMethod::SSAO, .temporal = true});
    rig.ao().resetHistory();
    rig.scene().update(0.02);
    rig.renderFrame(0.02);
    const FloatImage before = rig.depth();
    node.setTranslation({0.02f * f.extent, -0.015f * f.extent, 0.03f * f.extent});
    rig.scene().update(0.07);   // half a keyframe on at 10 fps
    rig.renderFrame(0.07);
    const FloatImage depth = rig.depth();
    const FloatImage motion = rig.readFloat(rig.ao().gbufferTextures().motion, 4);
    ASSERT_EQ(motion.width, kSize);

    // The last frame's depth at a texture-space point (rows top first), bilinear over
    // surface texels only; 0 where any tap has none.
    auto depthBefore = [&](glm::vec2 uv) {
        const float x = uv.x * kSize - 0.5f, y = (1.0f - uv.y) * kSize - 0.5f;
        const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        if (x0 < 0 || y0 < 0 || x0 + 1 >= kSize || y0 + 1 >= kSize) return 0.0f;
        const float a = before.at(x0, y0), b = before.at(x0 + 1, y0), c = before.at(x0, y0 + 1), d = before.at(x0 + 1, y0 + 1);
        if (!(a > 0 && b > 0 && c > 0 && d > 0)) return 0.0f;
        const float fx = x - float(x0), fy = y - float(y0);
        return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy;
    };
    int pixels = 0, hits = 0, stillHits = 0;
    double moved = 0;
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            const float z = depth.at(x, y);
            if (!(z > 0)) continue;
            // Texture space has v up; readbacks are top row first.
            const glm::vec2 uv((float(x) + 0.5f) / kSize, 1.0f - (float(y) + 0.5f) / kSize);
            const glm::vec2 m(motion.at(x, y, 0), motion.at(x, y, 1));
            const float was = depthBefore(uv - m), still = depthBefore(uv);
            if (!(was > 0) || !(still > 0)) continue;   // disoccluded or at a silhouette
            ++pixels;
            moved += glm::length(m) * kSize;
            hits += std::abs(was - motion.at(x, y, 2) * z) < 0.01f * z;
            stillHits += std::abs(still - z) < 0.01f * z;
        }
    ASSERT_GT(pixels, 200);
    std::printf("[ info     ] %d pixels, mean motion %.2f pixels: %.1f%% land on their last depth, %.1f%% without motion\n",
                pixels, moved / pixels, 100.0 * hits / pixels, 100.0 * stillHits / pixels);
    EXPECT_GT(moved / pixels, 1.0) << "the model must move on screen";
    EXPECT_GT(hits, pixels * 85 / 100);   // the rest: limbs crossing, bilinear depth over curved parts
    EXPECT_LT(stillHits, pixels / 2);
}

} // namespace
} // namespace rtgi::test
