// The model-format registry (ModelFormat.h): one row per format, names and extensions
// unique, detection by content and extension, and loadModel reading every row's files,
// OpenMesh's formats included.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <string>

#include "TestData.h"
#include "core/Error.h"
#include "model/ModelFactory.h"
#include "model/ModelFormat.h"

namespace rtgi {
namespace {

namespace fs = std::filesystem;

std::vector<std::byte> bytes(const std::string& s) {
    std::vector<std::byte> b(s.size());
    for (std::size_t i = 0; i < s.size(); ++i) b[i] = std::byte(s[i]);
    return b;
}

fs::path write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// One triangle, with normals and texture coordinates, in each text format OpenMesh reads.
const char* kPly =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n2 0 0\n0 1 0\n3 0 1 2\n";
const char* kOff = "OFF\n3 1 0\n0 0 0\n2 0 0\n0 1 0\n3 0 1 2\n";
const char* kStl =
    "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
    "endsolid t\n";

TEST(ModelFormats, OneRowPerFormatWithUniqueNamesAndExtensions) {
    ASSERT_EQ(modelFormats().size(), kModelFormatCount);
    std::set<std::string> names, extensions;
    for (std::size_t i = 0; i < modelFormats().size(); ++i) {
        const ModelFormatInfo& f = modelFormats()[i];
        EXPECT_EQ(static_cast<std::size_t>(f.format), i);
        EXPECT_TRUE(names.insert(f.name).second) << f.name;
        EXPECT_TRUE(extensions.insert(f.extension).second) << f.extension;
        EXPECT_EQ(formatForExtension(std::string("x") + f.extension), f.format) << f.name;
        EXPECT_STREQ(toString(f.format), f.name);
    }
    EXPECT_EQ(formatLabels(), "3DS, OBJ, MD2, OFF, PLY, STL, OM");
}

TEST(ModelFormats, ExtensionsMatchInAnyCaseAndUnknownOnesGiveNothing) {
    EXPECT_EQ(formatForExtension("a/b/Sibenik.3DS"), ModelFormat::ThreeDS);
    EXPECT_EQ(formatForExtension("bunny.PlY"), ModelFormat::Ply);
    EXPECT_FALSE(formatForExtension("scene.json"));
    EXPECT_FALSE(formatForExtension("noextension"));
}

TEST(ModelFormats, WhatEachFormatHolds) {
    EXPECT_TRUE(formatInfo(ModelFormat::Obj).holds & kHoldsMaterials);
    EXPECT_FALSE(formatInfo(ModelFormat::Ply).holds & kHoldsMaterials);
    EXPECT_TRUE(formatInfo(ModelFormat::Md2).holds & kHoldsFrames);
    EXPECT_TRUE(formatInfo(ModelFormat::ThreeDS).holds & kHoldsCameras);
    EXPECT_FALSE(formatInfo(ModelFormat::Stl).holds & kHoldsNormals);
    EXPECT_TRUE(formatInfo(ModelFormat::Stl).zUp);
    EXPECT_FALSE(formatInfo(ModelFormat::Off).zUp);
}

TEST(ModelFormats, ContentDecidesExceptForFormatsThatCheckTheirOwnHeader) {
    // 3DS and MD2 are known by their first bytes whatever the name says...
    EXPECT_EQ(detectFormat(bytes("MM\x10\x00"), "misnamed.obj"), ModelFormat::ThreeDS);
    EXPECT_EQ(detectFormat(bytes("IDP2"), "noextension"), ModelFormat::Md2);
    EXPECT_EQ(detectFormat(bytes("v 0 0 0\n"), "a.obj"), ModelFormat::Obj);
    // ...but a binary STL's header is free text and may start like a 3DS chunk.
    EXPECT_EQ(detectFormat(bytes("MM binary stl header"), "part.stl"), ModelFormat::Stl);
    EXPECT_FALSE(detectFormat(bytes("hello"), "a.txt"));
}

TEST(ModelFormats, LoadModelReadsPlyOffAndStl) {
    const fs::path dir = test::outputDir("ModelFormats");
    for (auto [name, text, format] : {std::tuple{"t.ply", kPly, ModelFormat::Ply}, std::tuple{"t.off", kOff, ModelFormat::Off},
                                      std::tuple{"T.STL", kStl, ModelFormat::Stl}}) {
        const C3DModel m = loadModel(write(dir / name, text));
        EXPECT_EQ(m.format, format) << name;
        EXPECT_EQ(m.triangleCount(), 1u) << name;
        EXPECT_EQ(m.bounds().max, glm::vec3(2, 1, 0)) << name;
        EXPECT_EQ(m.summary().substr(0, 4), std::string(toString(format)) + ":") << name;
    }
}

TEST(ModelFormats, UnknownFormatAndMemoryReadsOfFileFormatsAreNamedErrors) {
    try {
        loadModelFromMemory(bytes(kPly), "mem.ply");
        FAIL() << "a PLY read from memory";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("mem.ply: PLY is read from files only"), std::string::npos) << e.what();
    }
    try {
        loadModelFromMemory(bytes("hello"), "a.txt");
        FAIL() << "a .txt loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("unsupported format (expected 3DS, OBJ, MD2, OFF, PLY, STL, OM)"),
                  std::string::npos)
            << e.what();
    }
    const fs::path bad = write(test::outputDir("ModelFormats") / "bad.ply", "not a ply\n");
    try {
        loadModel(bad);
        FAIL() << "a bad PLY loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(bad.string() + ": byte 0: not a PLY file"), std::string::npos) << e.what();
    }
}

TEST(ModelFormats, EveryRowHasExactlyOneReader) {
    for (const ModelFormatInfo& f : modelFormats())
        EXPECT_NE(f.fromMemory == nullptr, f.fromFile == nullptr) << f.name << ": from memory or from a file, not both or neither";
}

} // namespace
} // namespace rtgi
