#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "Writers.h"
#include "core/Error.h"
#include "model/C3dsModel.h"

using namespace rtgi;
using namespace rtgi::test;

namespace {
std::string error3ds(const Bytes& b) {
    try {
        C3DModel m = C3dsModel(b, "t.3ds");
        m.validate();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}
// Offset of the first occurrence of a chunk id (little-endian) in b.
std::size_t find(const Bytes& b, std::uint16_t id, std::size_t from = 0) {
    for (std::size_t i = from; i + 1 < b.size(); ++i)
        if (std::uint8_t(b[i]) == (id & 0xFF) && std::uint8_t(b[i + 1]) == (id >> 8)) return i;
    return b.size();
}
void set16(Bytes& b, std::size_t at, std::uint16_t v) { b[at] = std::byte(v & 0xFF); b[at + 1] = std::byte(v >> 8); }
void set32(Bytes& b, std::size_t at, std::uint32_t v) { for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::byte((v >> (8 * i)) & 0xFF); }
} // namespace

TEST(ThreeDS, Synthetic) {
    auto b = make3ds();
    C3DModel m = C3dsModel(b, "t.3ds");
    m.validate();
    EXPECT_EQ(m.format, rtgi::ModelFormat::ThreeDS);
    EXPECT_EQ(m.triangleCount(), 2u);
    ASSERT_EQ(m.materials.size(), 1u);
    EXPECT_EQ(m.materials[0].name, "red");
    EXPECT_EQ(m.materials[0].diffuse, glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(m.materials[0].shininess, 64.0f);
    ASSERT_EQ(m.textures.size(), 1u);
    EXPECT_EQ(m.textures[0].name, "tex.png");
    ASSERT_EQ(m.meshes.size(), 1u);
    EXPECT_EQ(m.meshes[0].name, "quad");
    EXPECT_EQ(m.meshes[0].material, 0);
    EXPECT_EQ(m.vertexCount(), 4u);  // one smoothing group, coplanar: shared vertices
    ASSERT_EQ(m.cameras.size(), 1u);
    EXPECT_EQ(m.cameras[0].position, glm::vec3(0, 0, 5));
    EXPECT_FLOAT_EQ(m.cameras[0].lensMm, 35.0f);
}

TEST(ThreeDS, TruncatedAtEveryLength) {
    auto b = make3ds();
    for (std::size_t n = 0; n < b.size(); ++n) {
        Bytes t(b.begin(), b.begin() + std::ptrdiff_t(n));
        // The main chunk's length is clamped to the file, so a cut inside a child must
        // be reported as a child overrunning, never read past.
        std::string e = error3ds(t);
        (void)e;
    }
    // Cut with the lengths fixed up to match: every prefix parses or fails cleanly.
    for (std::size_t n = 6; n < b.size(); ++n) {
        Bytes t(b.begin(), b.begin() + std::ptrdiff_t(n));
        set32(t, 2, std::uint32_t(n));
        (void)error3ds(t);
    }
}

TEST(ThreeDS, BadCountsAndIndices) {
    auto base = make3ds();
    {
        auto b = base;
        set16(b, find(b, 0x4110) + 6, 60000);  // vertex count
        EXPECT_NE(error3ds(b).find("vertex count 60000 exceeds"), std::string::npos);
    }
    {
        auto b = base;
        set16(b, find(b, 0x4120) + 6, 65535);
        EXPECT_NE(error3ds(b).find("face count"), std::string::npos);
    }
    {
        auto b = base;
        set16(b, find(b, 0x4120) + 8, 9);  // first face index
        EXPECT_NE(error3ds(b).find("face index 9 out of range"), std::string::npos);
    }
    {
        auto b = base;
        std::size_t g = find(b, 0x4130);
        set16(b, g + 6 + 4 + 2, 7);  // material group face 0 := 7 ("red\0" is 4 bytes)
        EXPECT_NE(error3ds(b).find("material face index 7"), std::string::npos);
    }
    {
        auto b = base;
        set32(b, find(b, 0x4110) + 2, 0xFFFFFFF0u);  // chunk length past parent
        EXPECT_NE(error3ds(b).find("runs past its parent"), std::string::npos);
    }
    {
        auto b = base;
        set32(b, find(b, 0x4110) + 2, 3);
        EXPECT_NE(error3ds(b).find("below 6"), std::string::npos);
    }
    {
        auto b = base;
        set16(b, find(b, 0x4110) + 6, 0);  // zero vertices: faces then index nothing
        EXPECT_NE(error3ds(b).find("out of range"), std::string::npos);
    }
    {
        auto b = base;
        set16(b, find(b, 0x4120) + 6, 0);  // zero faces, groups then point past
        EXPECT_NE(error3ds(b), "");
    }
    {
        auto b = base;  // unterminated object name: overwrite the NUL after "quad"
        std::size_t o = find(b, 0x4000, find(b, 0xAFFF));
        for (std::size_t i = o + 6; i < b.size(); ++i) if (b[i] == std::byte{0}) { b[i] = std::byte{'x'}; break; }
        (void)error3ds(b);  // the next NUL is inside the chunk; must not crash either way
    }
    EXPECT_NE(error3ds(Bytes{}).find("too short"), std::string::npos);
    EXPECT_NE(error3ds(bytesOf("hello world")).find("not a 3DS"), std::string::npos);
}

TEST(ThreeDS, NonFiniteRejected) {
    EXPECT_NE(error3ds(make3ds(std::numeric_limits<float>::quiet_NaN())).find("not a finite"), std::string::npos);
    EXPECT_NE(error3ds(make3ds(std::numeric_limits<float>::infinity())).find("not a finite"), std::string::npos);
}

TEST(ThreeDS, DeepNestingIsHarmless) {
    // 1000 levels of main-in-main: only the grammar's containers are entered, so this
    // is skipped by length and cannot grow a stack.
    Bytes b = chunk(0x0001, {});
    for (int i = 0; i < 1000; ++i) b = chunk(0x4D4D, b);
    EXPECT_EQ(error3ds(b), "");
}
