#include <gtest/gtest.h>

#include <cmath>

#include "Writers.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/CObjModel.h"
#include "model/ModelFactory.h"

using namespace rtgi;
using rtgi::test::bytesOf;

namespace {

C3DModel obj(const std::string& text, LoadOptions opt = {}) {
    auto b = bytesOf(text);
    C3DModel m = CObjModel(b, "test.obj", opt);
    m.validate();
    return m;
}

std::string objError(const std::string& text) {
    try {
        obj(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

} // namespace

TEST(Obj, TriangleAndQuad) {
    auto m = obj(std::string(kQuad) + "f 1 2 3\nf 1 2 3 4\n");
    EXPECT_EQ(m.triangleCount(), 3u);
    EXPECT_EQ(m.format, rtgi::ModelFormat::Obj);
    for (auto& v : m.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
}

TEST(Obj, NegativeIndices) {
    auto m = obj(std::string(kQuad) + "f -4 -3 -2 -1\n");
    EXPECT_EQ(m.triangleCount(), 2u);
    auto b = m.bounds();
    EXPECT_EQ(b.min, glm::vec3(0.0f));
    EXPECT_EQ(b.max, glm::vec3(1, 1, 0));
}

TEST(Obj, AllCornerForms) {
    auto m = obj(std::string(kQuad) + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 2\n"
                 "f 1 2 3\nf 1/1 2/2 3/3\nf 1//1 2//1 3//1\nf 1/1/1 2/2/1 3/3/1\n");
    EXPECT_EQ(m.triangleCount(), 4u);
    for (auto& v : m.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
}

TEST(Obj, ConcavePolygonStaysInside) {
    // An L shape: a fan from corner 0 would put a triangle outside the polygon.
    auto m = obj("v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 3 4 5 6 1 2\n");
    ASSERT_EQ(m.triangleCount(), 4u);
    float area = 0;
    for (std::size_t t = 0; t < 4; ++t) {
        auto& ix = m.meshes[0].indices;
        glm::vec3 a = m.vertices[ix[3 * t]].position, b = m.vertices[ix[3 * t + 1]].position,
                  c = m.vertices[ix[3 * t + 2]].position;
        glm::vec3 n = glm::cross(b - a, c - a);
        EXPECT_GE(n.z, -1e-6f) << "triangle " << t << " flipped: not inside the polygon";
        area += glm::length(n) / 2;
    }
    EXPECT_NEAR(area, 3.0f, 1e-5f);
}

TEST(Obj, ConcaveQuad) {
    // Arrow head: concave at corner 3 (index 2 zero-based is the reflex one below).
    auto m = obj("v 0 0 0\nv 2 1 0\nv 0 2 0\nv 0.5 1 0\nf 1 2 3 4\n");
    ASSERT_EQ(m.triangleCount(), 2u);
    float area = 0;
    for (std::size_t t = 0; t < 2; ++t) {
        auto& ix = m.meshes[0].indices;
        glm::vec3 a = m.vertices[ix[3 * t]].position, b = m.vertices[ix[3 * t + 1]].position,
                  c = m.vertices[ix[3 * t + 2]].position;
        area += glm::cross(b - a, c - a).z / 2;
    }
    EXPECT_NEAR(area, 1.5f, 1e-5f);
}

TEST(Obj, PointsAndLinesDropped) {
    auto m = obj(std::string(kQuad) + "p 1 2\nl 1 2 3\nf 1\nf 1 2\nf 1 2 3\n");
    EXPECT_EQ(m.triangleCount(), 1u);
}

TEST(Obj, OddTextForms) {
    std::string crlf = "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n";
    EXPECT_EQ(obj(crlf).triangleCount(), 1u);
    EXPECT_EQ(obj("\xEF\xBB\xBF" + crlf).triangleCount(), 1u);
    EXPECT_EQ(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3").triangleCount(), 1u);  // no final newline
    EXPECT_EQ(obj("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n").triangleCount(), 1u);  // colours
    EXPECT_EQ(obj("  v\t0   0 0  \nv +1 0. 0e0\nv 0 1e0 0\n\n\nf  1   2  3   \n").triangleCount(), 1u);
    // UTF-16 LE with BOM.
    std::string u16 = "\xFF\xFE";
    for (char c : crlf) { u16 += c; u16 += '\0'; }
    EXPECT_EQ(obj(u16).triangleCount(), 1u);
    // A long line: one polygon with 5000 corners on a circle.
    std::string big;
    for (int i = 0; i < 5000; ++i)
        big += "v " + std::to_string(std::cos(i * 6.2831853 / 5000)) + " " + std::to_string(std::sin(i * 6.2831853 / 5000)) + " 0\n";
    big += "f";
    for (int i = 1; i <= 5000; ++i) {
        big += ' ';
        big += std::to_string(i);
    }
    EXPECT_EQ(obj(big).triangleCount(), 4998u);
}

TEST(Obj, GroupsAndMaterials) {
    LoadOptions opt;
    opt.readFile = [](const std::string& n) -> std::optional<std::vector<std::byte>> {
        if (n == "my lib.mtl")
            return bytesOf("newmtl red stone\nKd 1 0 0\nKa 0.1 0.1 0.1\nKs 0.5 0.5 0.5\nNs 32\nd 0.5\nillum 2\n"
                           "map_Kd -s 1 1 1 -bm 0.5 tex dir\\Red Stone.PNG\nbump red-bump.png\n"
                           "newmtl glass\nTr 0.25\nmap_d alpha.png\n");
        return std::nullopt;
    };
    auto m = obj(std::string(kQuad) + "mtllib my lib.mtl\no thing\nusemtl red stone\nf 1 2 3\ng other\nf 1 3 4\n"
                 "usemtl glass\nf 1 2 4\ng thing\nusemtl red stone\nf 2 3 4\n", opt);
    ASSERT_EQ(m.materials.size(), 2u);
    EXPECT_EQ(m.meshes.size(), 3u);
    const Material& red = m.materials[0];
    EXPECT_EQ(red.name, "red stone");
    EXPECT_EQ(red.diffuse, glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(red.shininess, 32.0f);
    EXPECT_FLOAT_EQ(red.opacity, 0.5f);
    ASSERT_GE(red.texture(TextureRole::Diffuse), 0);
    EXPECT_EQ(m.textures[std::size_t(red.texture(TextureRole::Diffuse))].name, "tex dir\\Red Stone.PNG");
    ASSERT_GE(red.texture(TextureRole::Bump), 0);
    EXPECT_FLOAT_EQ(m.materials[1].opacity, 0.75f);
    EXPECT_GE(m.materials[1].texture(TextureRole::Opacity), 0);
    EXPECT_EQ(m.meshes[0].name, "thing");
    EXPECT_EQ(m.meshes[0].triangleCount(), 2u);  // "thing"/"red stone" gathered
}

TEST(Obj, UnknownMaterialAndMissingLibraryWarn) {
    int warnings = 0;
    ScopedLogSink sink([&](LogLevel l, std::string_view) { warnings += l == LogLevel::Warning; });
    auto m = obj(std::string(kQuad) + "mtllib none.mtl\nusemtl nothing\nf 1 2 3\n");
    EXPECT_EQ(warnings, 2);
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.meshes[0].material, 0);
}

TEST(Obj, SmoothingGroups) {
    // Two faces folded 90 degrees along the shared edge 1-2.
    std::string fold = "v 0 0 0\nv 0 1 0\nv -1 0 0\nv 0 0 1\n";
    auto flat = obj(fold + "s off\nf 1 2 3\nf 2 1 4\n");
    auto smooth = obj(fold + "s 1\nf 1 2 3\nf 2 1 4\n");
    auto apart = obj(fold + "s 1\nf 1 2 3\ns 2\nf 2 1 4\n");
    EXPECT_EQ(flat.vertexCount(), 6u);
    EXPECT_EQ(smooth.vertexCount(), 4u);
    EXPECT_EQ(apart.vertexCount(), 6u);
    for (auto& v : smooth.vertices)
        if (v.position.y == 0.0f && v.position.x == 0.0f && v.position.z == 0.0f) {
            EXPECT_NEAR(v.normal.x, -v.normal.z, 1e-5f);  // the bisector of +Z and -X
        }
}

TEST(Obj, Errors) {
    EXPECT_NE(objError(std::string(kQuad) + "f 1 2 5\n").find("line 5"), std::string::npos);
    EXPECT_NE(objError(std::string(kQuad) + "f 0 1 2\n").find("out of range"), std::string::npos);
    EXPECT_NE(objError(std::string(kQuad) + "f -5 1 2\n").find("out of range"), std::string::npos);
    EXPECT_NE(objError(std::string(kQuad) + "f 1/9 2 3\n").find("texture"), std::string::npos);
    EXPECT_NE(objError(std::string(kQuad) + "f 1//9 2 3\n").find("normal"), std::string::npos);
    EXPECT_NE(objError("v 1 2\n").find("line 1"), std::string::npos);
    EXPECT_NE(objError("v nan 0 0\n").find("finite"), std::string::npos);
    EXPECT_NE(objError("v 0 inf 0\n").find("finite"), std::string::npos);
    EXPECT_NE(objError("v 0 0 1e999\n").find("finite"), std::string::npos);
    EXPECT_NE(objError("v a b c\n").find("number"), std::string::npos);
    EXPECT_NE(objError(std::string(kQuad) + "f 1 2 x\n").find("corner"), std::string::npos);
    EXPECT_NE(objError(std::string(kQuad) + "f 1 2 99999999999999999999999\n").find("corner"), std::string::npos);
    EXPECT_EQ(objError("v 1e-999 0 0\n"), "");  // underflow is zero, not an error
}

TEST(Obj, TruncatedEverywhere) {
    std::string text = std::string(kQuad) + "vt 0 0\nvt 1 1\nvn 0 0 1\ns 1\nusemtl x\nf 1/1/1 2/2/1 3/1/1 4/2/1\nf -1 -2 -3\n";
    for (std::size_t n = 0; n <= text.size(); ++n) {
        try {
            obj(text.substr(0, n));
        } catch (const Error&) {
        }
    }
}
