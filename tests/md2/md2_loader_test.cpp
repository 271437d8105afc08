#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>
#include <tuple>

#include "TestData.h"
#include "Writers.h"
#include "core/Error.h"
#include "model/CMd2Model.h"
#include "model/Md2Normals.h"
#include "model/ModelFactory.h"
#include "model/Normals.h"

using namespace rtgi;
using namespace rtgi::test;

namespace {
std::string errorMd2(const Bytes& b) {
    try {
        C3DModel m = CMd2Model(b, "t.md2");
        m.validate();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
void set32(Bytes& b, std::size_t at, std::uint32_t v) { for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::byte((v >> (8 * i)) & 0xFF); }
} // namespace

TEST(Md2Normals, TableIsUnitAndGeodesic) {
    const auto& t = md2Normals();
    ASSERT_EQ(t.size(), 162u);
    std::set<std::tuple<float, float, float>> distinct;
    for (const auto& n : t) {
        EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
        distinct.insert({n.x, n.y, n.z});
    }
    EXPECT_EQ(distinct.size(), 162u);
    // A frequency-4 geodesic sphere: every vector's nearest neighbour is 14-18 degrees away.
    for (std::size_t i = 0; i < t.size(); ++i) {
        float best = -2;
        for (std::size_t j = 0; j < t.size(); ++j) if (i != j) best = std::max(best, glm::dot(t[i], t[j]));
        float deg = std::acos(best) * 57.29578f;
        EXPECT_GT(deg, 14.0f);
        EXPECT_LT(deg, 18.0f);
    }
}

TEST(Md2, Synthetic) {
    auto b = makeMd2();
    C3DModel m = CMd2Model(b, "t.md2");
    m.validate();
    EXPECT_EQ(m.triangleCount(), 1u);
    EXPECT_EQ(m.frameCount(), 3u);
    ASSERT_EQ(m.animations.size(), 2u);
    EXPECT_EQ(m.animations[0].name, "stand");
    EXPECT_EQ(m.animations[0].count, 2);
    EXPECT_EQ(m.animations[1].name, "run");
    EXPECT_EQ(m.animations[1].first, 2);
    ASSERT_EQ(m.textures.size(), 1u);
    EXPECT_EQ(m.textures[0].name, "skin0.pcx");
    std::vector<glm::vec3> p, n;
    interpolateMd2(*m.keyframes, 0, 2, 0.5f, p, n);
    for (std::size_t i = 0; i < p.size(); ++i) {
        float v = float(m.keyframes->sourceVertex[i]);
        EXPECT_NEAR(p[i].x, v + 1.0f, 1e-6f);  // frame 0 at x = v, frame 2 at x = v + 2
        EXPECT_NEAR(glm::length(n[i]), 1.0f, 1e-6f);
    }
    EXPECT_THROW(interpolateMd2(*m.keyframes, 0, 3, 0.5f, p, n), Error);
    EXPECT_EQ(md2AnimationName("crattak09"), "crattak");
    EXPECT_EQ(md2AnimationName("run_3"), "run");
    EXPECT_EQ(md2AnimationName("123"), "123");
}

TEST(Md2, UnterminatedSkinName) {
    Md2Spec s;
    s.unterminatedSkin = true;
    C3DModel m = CMd2Model(makeMd2(s), "t.md2");
    ASSERT_EQ(m.textures.size(), 1u);
    EXPECT_EQ(m.textures[0].name.size(), 64u);
}

TEST(Md2, TruncatedAtEveryLength) {
    auto b = makeMd2();
    for (std::size_t n = 0; n < b.size(); ++n) {
        Bytes t(b.begin(), b.begin() + std::ptrdiff_t(n));
        EXPECT_NE(errorMd2(t), "") << "prefix of " << n << " bytes accepted";
    }
}

TEST(Md2, HeaderChecks) {
    auto base = makeMd2();
    auto with = [&](std::size_t at, std::uint32_t v) { auto b = base; set32(b, at, v); return errorMd2(b); };
    EXPECT_NE(with(0, 0x12345678).find("IDP2"), std::string::npos);
    EXPECT_NE(with(4, 7).find("version 7"), std::string::npos);
    EXPECT_NE(with(8, 0).find("skin size"), std::string::npos);
    EXPECT_NE(with(16, 8).find("frame size"), std::string::npos);
    EXPECT_NE(with(20, 33).find("skin count"), std::string::npos);
    EXPECT_NE(with(24, 0).find("vertex"), std::string::npos);
    EXPECT_NE(with(24, 100000).find("vertex count"), std::string::npos);
    EXPECT_NE(with(32, 0x7FFFFFFF).find("triangle count"), std::string::npos);
    EXPECT_NE(with(40, 0).find("frame"), std::string::npos);
    EXPECT_NE(with(40, 0xFFFFFFFF).find("frame count"), std::string::npos);
    EXPECT_NE(with(48, 0x7FFFFFF0).find("past the end"), std::string::npos);
    EXPECT_NE(with(56, 0xFFFFFFF0).find("frames"), std::string::npos);
    EXPECT_NE(with(60, std::uint32_t(base.size())).find("GL commands"), std::string::npos);
    EXPECT_NE(with(64, std::uint32_t(base.size() + 1)).find("end offset"), std::string::npos);
    // Triangle index out of range: first xyz index of triangle 0.
    {
        auto b = base;
        std::size_t ofsTris = 68 + 64 + 4 * 3;
        b[ofsTris] = std::byte{9};
        EXPECT_NE(errorMd2(b).find("triangle vertex index 9"), std::string::npos);
        b = base;
        b[ofsTris + 6] = std::byte{9};
        EXPECT_NE(errorMd2(b).find("texture index 9"), std::string::npos);
    }
    // GL commands (the last 44 bytes: a count of 3, three (s, t, index), a 0): broken ones
    // are refused though nothing draws from them.
    {
        const std::size_t gl = base.size() - 44;
        EXPECT_NE(with(gl + 12, 7).find("GL command vertex index 7 out of range"), std::string::npos);
        EXPECT_NE(with(gl + 24, 0xFFFFFFFF).find("GL command vertex index -1 out of range"), std::string::npos);
        EXPECT_NE(with(gl, 100).find("GL command of 100 vertices runs past its section"), std::string::npos);
        EXPECT_EQ(with(gl + 12, 2), "") << "a command naming the last vertex is fine";
    }
    Md2Spec s;
    s.normalIndex = 200;
    EXPECT_NE(errorMd2(makeMd2(s)).find("normal index 200"), std::string::npos);
    s = {};
    s.numTris = 0;
    EXPECT_EQ(errorMd2(makeMd2(s)), "");  // zero triangles is odd but valid
}

// A frame after the first (only frame 0 is decoded at load) whose scale makes its
// positions overflow to infinity must be refused at load (fuzz/fuzz_md2.cpp reaches it).
TEST(Md2, FrameScaleThatOverflowsIsRefused) {
    const auto base = makeMd2();
    const std::size_t frame1 = 68 + 64 + 4 * 3 + 12 + (40 + 4 * 3);
    auto withFloat = [&](std::size_t at, float v) {
        auto b = base;
        std::uint32_t u;
        std::memcpy(&u, &v, 4);
        set32(b, at, u);
        return errorMd2(b);
    };
    const std::string scale = withFloat(frame1, -2.7e38f);
    EXPECT_NE(scale.find("t.md2: byte " + std::to_string(frame1) + ": frame scale and translate reach coordinate"),
              std::string::npos) << scale;
    const std::string translate = withFloat(frame1 + 12 + 4, 2e18f);
    EXPECT_NE(translate.find("beyond +-1e18"), std::string::npos) << translate;
    EXPECT_EQ(withFloat(frame1 + 8, 3.9e15f), "");  // 255 x 3.9e15 is still inside the range
}

TEST(Md2, FaerieNormalsMatchGeometry) {
    auto path = systemFile("/usr/share/assimp/models/MD2/faerie.md2");
    if (!path) RTGI_SKIP_MISSING() << "assimp-testmodels not installed (faerie.md2)";
    C3DModel m = loadModel(*path);
    EXPECT_EQ(m.frameCount(), 198u);
    EXPECT_EQ(m.animations.front().name, "stand");
    EXPECT_EQ(m.animations.front().count, 40);
    EXPECT_TRUE(m.textures.empty());  // faerie.md2 names no skins (num_skins = 0)
    // The table's order is right if the stored normals agree with the geometry's.
    std::vector<glm::vec3> pos;
    for (auto& v : m.vertices) pos.push_back(v.position);
    std::vector<std::uint32_t> groups(m.triangleCount(), 1);
    std::vector<glm::vec3> computed;
    computeCornerNormals(pos, m.meshes[0].indices, groups, SmoothingMode::Bitmask, computed);
    double sum = 0;
    for (std::size_t i = 0; i < computed.size(); ++i) sum += glm::dot(computed[i], m.vertices[m.meshes[0].indices[i]].normal);
    std::printf("faerie: mean cos(stored, computed) = %.3f\n", sum / double(computed.size()));
    EXPECT_GT(sum / double(computed.size()), 0.7) << "MD2 normals disagree with the winding or the table order";
}
