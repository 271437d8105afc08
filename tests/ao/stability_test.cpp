// Numerical stability at the extremes: every AO method, with and without blur,
// fp16/fp32 normals, full/half resolution, over the set-ups in extremes() below. Each render
// must leave no NaN or Inf in the ND-buffer (normal, depth, HAAO's coarse buffer) or the
// occlusion buffer, occlusion must lie in [0, 1], and nothing may fail validation or log
// an error. (The blur's intermediate ao.blurH is not read: the unblurred ao.raw is read by
// the same configuration without blur, and ao.raw+ao.blurred share one texture.)
#include <gtest/gtest.h>

#include <chrono>
#include <functional>

#include "AOTestCases.h"

namespace rtgi::test {
namespace {
using namespace rtgi::ao;


// Checks every buffer the last render left; returns how many values were bad.
std::size_t checkBuffers(COffscreenRenderer& rig, const std::string& what) {
    std::size_t bad = 0;
    auto report = [&](const char* buffer, std::size_t i, float v) {
        if (bad++ < 3) ADD_FAILURE() << what << ": " << buffer << "[" << i << "] = " << v;
    };
    const auto g = rig.ao().gbufferTextures();
    const std::vector<float> depth = rig.readFloat(g.depth, 1).pixels;
    EXPECT_EQ(depth.size(), std::size_t(rig.width()) * rig.height()) << what;
    for (std::size_t i = 0; i < depth.size(); ++i)
        if (!std::isfinite(depth[i]) || depth[i] < 0.0f) report("depth", i, depth[i]);
    if (std::size_t(rig.width()) * rig.height() <= 1024 * 1024) {   // 4096^2 RGBA32F would be 256 MiB
        const std::vector<float> n = rig.readFloat(g.normal, 4).pixels;
        for (std::size_t i = 0; i < n.size(); ++i)
            if (!std::isfinite(n[i]) || std::abs(n[i]) > 1.001f) report("normal", i, n[i]);
    }
    if (g.coarse.valid()) {
        const std::vector<float> c = rig.readFloat(g.coarse, 4).pixels;
        for (std::size_t i = 0; i < c.size(); ++i)
            if (!std::isfinite(c[i])) report("coarse", i, c[i]);
    }
    if (const render::TextureHandle bent = rig.ao().bentNormalTexture(); bent.valid()) {
        // Unit directions where there is a surface, zero elsewhere.
        const std::vector<float> b = rig.readFloat(bent, 4).pixels;
        for (std::size_t i = 0; i + 3 < b.size(); i += 4) {
            const float length = std::sqrt(b[i] * b[i] + b[i + 1] * b[i + 1] + b[i + 2] * b[i + 2]);
            const bool surface = b[i + 3] > 0.5f;
            if (!std::isfinite(length) || (surface ? std::abs(length - 1.0f) > 0.01f : length != 0.0f)) report("bent normal", i / 4, length);
        }
    }
    if (rig.ao().settings().method != AOMethod::None) {
        const std::vector<float> a = rig.occlusion().pixels;
        const auto* rec = rig.device().texture(rig.ao().occlusionTexture());
        EXPECT_TRUE(rec != nullptr) << what;
        if (rec) {
            EXPECT_EQ(a.size(), std::size_t(rec->width) * rec->height) << what;
        }
        for (std::size_t i = 0; i < a.size(); ++i)
            if (!std::isfinite(a[i]) || a[i] < 0.0f || a[i] > 1.0f) report("occlusion", i, a[i]);
    }
    EXPECT_EQ(rig.device().validation().count(), 0u) << what;
    rig.device().validation().clear();
    return bad;
}

// The ordinary test scene: a box and a sphere on a floor, 64x64, seen from 3 units.
void ordinaryScene(COffscreenRenderer& rig, const glm::vec3& offset = glm::vec3(0.0f)) {
    rig.resetScene();
    rig.add(makePlane(20, 20, 2), offset);
    rig.add(makeBox({1, 1, 1}), offset + glm::vec3(0, 0.5f, 0));
    rig.add(makeSphere(0.4f, 16, 8), offset + glm::vec3(0.9f, 0.4f, 0.3f));
    rig.camera().setPerspective(glm::radians(60.0f), 0.1f, 100.0f);
    rig.camera().lookAt(offset + glm::vec3(0.5f, 1.5f, 3.0f), offset + glm::vec3(0, 0.3f, 0));
}

// Zero-area triangles (repeated and collinear vertices, zero normals) among a few slivers
// so thin that only some pixel centres fall inside them.
MeshData degenerateMesh() {
    MeshData m;
    auto tri = [&](glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 n) {
        const auto base = std::uint32_t(m.vertices.size());
        m.vertices.push_back({a, n, {0, 0}});
        m.vertices.push_back({b, n, {1, 0}});
        m.vertices.push_back({c, n, {0, 1}});
        m.indices.insert(m.indices.end(), {base, base + 1, base + 2});
    };
    for (int i = 0; i < 8; ++i) {
        const float x = -1.0f + 0.25f * float(i);
        tri({x, 1, 0}, {x, 1, 0}, {x, 1, 0}, {0, 0, 1});                     // one point
        tri({x, 0, 0}, {x + 0.2f, 0.5f, 0}, {x + 0.4f, 1.0f, 0}, {0, 0, 0});  // collinear, zero normal
        tri({x, 0, 0.5f}, {x + 0.5f, 1.5f, 0.5f}, {x + 0.5f + 1e-4f, 1.5f, 0.5f}, {0, 0, 0});   // sliver
    }
    tri({-1, 0, 0.2f}, {1, 0, 0.2f}, {0, 1.2f, 0.2f}, {0, 0, 0});   // a proper face, zero normals
    return m;
}

struct Extreme {
    const char* name;
    std::function<void(COffscreenRenderer&, AOSettings&)> setup;
};

std::vector<Extreme> extremes() {
    return {
        {"ordinary", [](COffscreenRenderer& r, AOSettings&) { ordinaryScene(r); }},
        {"near1e-4far1e6",
         [](COffscreenRenderer& r, AOSettings&) { ordinaryScene(r); r.camera().setPerspective(glm::radians(60.0f), 1e-4f, 1e6f); }},
        {"near1far10",
         [](COffscreenRenderer& r, AOSettings&) { ordinaryScene(r); r.camera().setPerspective(glm::radians(60.0f), 1.0f, 10.0f); }},
        {"translated1e6", [](COffscreenRenderer& r, AOSettings&) { ordinaryScene(r, {1e6f, 0.0f, -1e6f}); }},
        {"radius1e-4", [](COffscreenRenderer& r, AOSettings& s) { ordinaryScene(r); s.radius = 1e-4f; }},
        {"radius1e4", [](COffscreenRenderer& r, AOSettings& s) { ordinaryScene(r); s.radius = 1e4f; }},
        {"samples1", [](COffscreenRenderer& r, AOSettings& s) { ordinaryScene(r); s.samples = 1; }},
        {"samples256", [](COffscreenRenderer& r, AOSettings& s) { ordinaryScene(r); s.samples = 256; }},
        {"viewport1x1", [](COffscreenRenderer& r, AOSettings&) { ordinaryScene(r); r.resize(1, 1); }},
        {"viewport3x7", [](COffscreenRenderer& r, AOSettings&) { ordinaryScene(r); r.resize(3, 7); }},
        {"degenerateTriangles",
         [](COffscreenRenderer& r, AOSettings&) {
             ordinaryScene(r);
             r.add(degenerateMesh(), {0, 0, 1.2f});
         }},
        {"cameraInsideClosedBox",
         [](COffscreenRenderer& r, AOSettings& s) {
             // Inside a closed box: its inward faces are back faces (culled or flipped by
             // the G-buffer), and a second box around the camera is cut by the near plane.
             ordinaryScene(r);
             r.add(makeBox({0.6f, 0.6f, 0.6f}), {0.5f, 1.5f, 3.0f});
             r.add(makeBox({0.05f, 0.05f, 0.05f}), {0.5f, 1.5f, 2.95f});
             s.radius = 2.0f;
         }},
        {"ortho",
         [](COffscreenRenderer& r, AOSettings&) {
             ordinaryScene(r);
             r.camera().setOrtho(4.0f, 0.0f, 50.0f);
         }},
    };
}

class AOStability : public ::testing::TestWithParam<MethodCase> {
protected:
    static void SetUpTestSuite() { rig_ = new TestRenderer("gl", 64, 64); }
    static void TearDownTestSuite() {
        delete rig_;
        rig_ = nullptr;
    }
    static TestRenderer* rig_;
};
TestRenderer* AOStability::rig_ = nullptr;

TEST_P(AOStability, NoNaNInfOrUnboundedValuesAtTheExtremes) {
    RTGI_REQUIRE_RENDERER(*rig_);
    const MethodCase m = GetParam();
    for (int config = 0; config < 8; ++config) {
        const bool blur = config & 1, fp32 = config & 2, half = config & 4;
        for (const Extreme& e : extremes()) {
            AOSettings s = m.applied({.samples = 16, .radius = 0.5f, .blur = blur, .fp32 = fp32, .halfResolution = half});
            // Half the configurations with bent normals on (GTAO and the bitmask write them).
            if (fp32) s.set("bentNormals", 1.0f);
            (*rig_)->resize(64, 64);
            e.setup(**rig_, s);
            (*rig_)->render(s);
            const std::string what = std::string(m.name) + (blur ? " blur" : "") + (fp32 ? " fp32" : " fp16") +
                                     (half ? " half" : " full") + " " + e.name;
            checkBuffers(**rig_, what);
            if (std::string(e.name) == "ordinary") {
                // The sweep must not pass vacuously: the ordinary scene has contact shadows.
                const std::vector<float> a = (*rig_)->occlusion().pixels;
                EXPECT_GT(*std::max_element(a.begin(), a.end()), 0.1f) << what << ": no occlusion at all";
            }
        }
    }
}

// Temporal accumulation and the denoise at the same extremes, over a few frames so the
// history is read back in: nothing non-finite or out of range in the AO buffer, the
// motion vectors or the history.
TEST_P(AOStability, TemporalAndDenoiseStayFiniteAtTheExtremes) {
    RTGI_REQUIRE_RENDERER(*rig_);
    const MethodCase m = GetParam();
    for (const bool half : {false, true})
        for (const Extreme& e : extremes()) {
            AOSettings s = m.applied({.samples = 16, .radius = 0.5f, .blur = half, .denoise = true, .temporal = true,
                                      .halfResolution = half});
            (*rig_)->resize(64, 64);
            e.setup(**rig_, s);
            (*rig_)->render(s, 0.0, 3);
            const std::string what = std::string(m.name) + " temporal+denoise" + (half ? " half+blur " : " ") + e.name;
            checkBuffers(**rig_, what);
            const auto g = (*rig_)->ao().gbufferTextures();
            ASSERT_TRUE(g.motion.valid()) << what;
            std::size_t bad = 0;
            for (float v : (*rig_)->readFloat(g.motion, 4).pixels)
                if (!std::isfinite(v) && bad++ < 3) ADD_FAILURE() << what << ": motion " << v;
            const std::vector<float> h = (*rig_)->readFloat((*rig_)->ao().historyTexture(), 4).pixels;
            ASSERT_FALSE(h.empty()) << what;
            for (std::size_t i = 0; i < h.size(); i += 4) {
                const bool ok = std::isfinite(h[i]) && h[i] >= 0.0f && h[i] <= 1.0f && h[i + 1] >= 0.0f &&
                                h[i + 1] <= float(kTemporalFrameCap) && std::isfinite(h[i + 2]) && std::isfinite(h[i + 3]);
                if (!ok && bad++ < 3)
                    ADD_FAILURE() << what << ": history texel " << i / 4 << " = " << h[i] << " " << h[i + 1] << " " << h[i + 2];
            }
        }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, AOStability, ::testing::ValuesIn(methodCases()),
                         [](const auto& i) { return std::string(i.param.name); });

// The largest viewport, for one method (SSAO, fp16, blurred): finite, bounded, and within
// llvmpipe's time and memory (the graph holds w*h*(8+4+4+4+2+4) bytes: 416 MiB here; the
// blur's pairs are RG16F, and the composite does the vertical pass, so no ao.blurred
// until the readback asks for it).
TEST(AOStabilityLarge, Viewport4096x4096) {
    TestRenderer made("gl", 4096, 4096);
    RTGI_REQUIRE_RENDERER(made);
    COffscreenRenderer& rig = *made;
    AOSettings s{.method = AOMethod::SSAO, .samples = 8, .radius = 0.5f, .blur = true};
    ordinaryScene(rig);
    const auto t0 = std::chrono::steady_clock::now();
    rig.render(s);
    rig.context().finish();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t bytes = 0;
    for (const auto& a : rig.ao().allocations()) bytes += a.bytes;
    EXPECT_EQ(bytes, std::size_t(4096) * 4096 * (8 + 4 + 4 + 4 + 2 + 4));
    const auto t1 = std::chrono::steady_clock::now();
    checkBuffers(rig, "SSAO 4096x4096");
    const double check = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    RecordProperty("render_seconds", std::to_string(seconds));
    std::printf("[ info     ] 4096x4096 SSAO+blur: first frame (build + render) %.2f s, readbacks and checks %.2f s, graph %.0f MiB\n",
                seconds, check, double(bytes) / 1048576.0);
    EXPECT_LT(seconds, 60.0) << "one 4096^2 frame took " << seconds << " s";
}

// Settings outside their ranges are clamped, not passed to the shaders.
TEST(AOStabilitySettings, OutOfRangeSettingsAreSanitised) {
    AOSettings s{.samples = 100000, .radius = NAN, .strength = 1e9f};
    s.set("falloff", -1).set("epsilon", INFINITY).set("bias", -3).set("coarseFactor", 0).set("neighbourhood", 7.6f);
    s = s.sanitised();
    EXPECT_EQ(s.samples, 256);
    EXPECT_EQ(s.radius, 1.0f);
    EXPECT_EQ(s.parameter("falloff"), 0.0f);
    EXPECT_EQ(s.parameter("epsilon"), findParameter("epsilon")->defaultValue);   // Inf becomes the default
    EXPECT_EQ(s.strength, 100.0f);
    EXPECT_EQ(s.parameter("bias"), 0.0f);
    EXPECT_EQ(s.parameter("coarseFactor"), 2.0f);
    EXPECT_EQ(s.parameter("neighbourhood"), 1.0f) << "a choice is clamped to its last value";
    EXPECT_EQ(AOSettings{.samples = 0}.sanitised().samples, 1);
}

} // namespace
} // namespace rtgi::test
