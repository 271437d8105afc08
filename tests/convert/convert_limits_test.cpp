// OFF, PLY, STL and OM headers that declare billions of elements in a few bytes: the
// counts are checked against the file size before OpenMesh (which reserves what a header
// announces) sees the file. Each load runs in a child under an address-space cap
// (tests/model/BoundedChild.h), so a count that got through would fail the test by
// running out of memory; each asserts the message names the file and the count.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "BoundedChild.h"
#include "TestData.h"
#include "model/ModelFactory.h"
#include "model/export/ModelExport.h"

using namespace rtgi;
namespace fs = std::filesystem;

namespace {

fs::path writeFile(const std::string& name, const std::string& bytes) {
    fs::path p = test::outputDir("convert-limits") / name;
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
}

std::string le32(std::uint32_t v) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[std::size_t(i)] = char((v >> (8 * i)) & 0xFF);
    return s;
}

std::string floats(int n) { return std::string(4 * std::size_t(n), '\0'); }

struct Case {
    const char* name;
    std::string bytes;
    const char* says;
};

test::BoundedResult loadBounded(const fs::path& p) {
    return test::runBounded([&] { return std::to_string(loadModel(p).triangleCount()) + " triangles"; });
}

} // namespace

TEST(ConvertLimits, DeclaredCountsInTheBillions) {
    const std::string plyHead = "ply\nformat ascii 1.0\n";
    const std::string plyVertex = "property float x\nproperty float y\nproperty float z\n";
    const std::string plyFace = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const Case cases[] = {
        {"billions.off", "OFF\n3000000000 1 0\n0 0 0\n3 0 0 0\n", "vertex count 3000000000 cannot fit"},
        {"faces.off", "OFF\n3 3000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "face count 3000000000 cannot fit"},
        {"dimension.off", "nOFF\n3\n3000000000 1 0\n0 0 0\n", "vertex count 3000000000 cannot fit"},
        {"binary.off", "OFF BINARY\n" + le32(2000000000u) + le32(1) + le32(0) + floats(9),
         "vertex count 2000000000 cannot fit"},
        {"binary-negative.off", "OFF BINARY\n" + le32(3) + le32(0xF0000000u) + le32(0) + floats(9),
         "binary OFF counts 3 and -268435456"},
        {"vertices.ply", plyHead + "element vertex 4000000000\n" + plyVertex + plyFace + "0 0 0\n",
         "PLY element 'vertex' count 4000000000 cannot fit"},
        // Within the file's byte count, but not at 12 bytes a binary vertex.
        {"binary.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 400\n" + plyVertex + plyFace + floats(300),
         "PLY element 'vertex' count 400 cannot fit"},
        {"together.ply",
         "ply\nformat binary_little_endian 1.0\nelement vertex 40\n" + plyVertex +
             "element face 500\nproperty list uchar int vertex_indices\nend_header\n" + floats(120),
         "PLY elements up to 'face' need at least 980 bytes"},
        {"billions.stl", std::string(80, '\0') + le32(4000000000u) + std::string(50, '\0'),
         "binary STL announces 4000000000 triangles"},
        {"billions.om", "OM" + std::string(2, '\0') + le32(4000000000u) + le32(1) + le32(3) + floats(8),
         "vertex count 4000000000 cannot fit"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path p = writeFile(c.name, c.bytes);
        auto r = loadBounded(p);
        ASSERT_EQ(r.outcome, test::Outcome::Error) << r;
        EXPECT_NE(r.text.find(p.string()), std::string::npos) << r;
        EXPECT_NE(r.text.find(c.says), std::string::npos) << "expected '" << c.says << "' in: " << r;
    }
}

// The checks leave sound files alone: the smallest honest file of each kind loads.
TEST(ConvertLimits, SmallestHonestFilesLoad) {
    const std::string tri = "0 0 0\n1 0 0\n0 1 0\n";
    const Case cases[] = {
        {"one.off", "OFF\n3 1 0\n" + tri + "3 0 1 2\n", "1 triangles"},
        {"one.ply",
         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + tri + "3 0 1 2\n",
         "1 triangles"},
        {"one.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\n"
                    "endfacet\nendsolid t\n",
         "1 triangles"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        auto r = loadBounded(writeFile(c.name, c.bytes));
        ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
        EXPECT_EQ(r.text, c.says);
    }
}
