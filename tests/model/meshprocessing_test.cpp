#include <gtest/gtest.h>

#include "Writers.h"
#include "model/CObjModel.h"
#include "model/MeshProcessing.h"
#include "model/Normals.h"

using namespace rtgi;

namespace {
C3DModel obj(const std::string& s) {
    auto b = test::bytesOf(s);
    return CObjModel(b, "t.obj");
}
} // namespace

TEST(MeshProcessing, NonManifoldNeverLosesATriangle) {
    // Three triangles on one edge (a "book"), a duplicate face, an opposite-wound twin,
    // and a degenerate one.
    auto m = obj("s 1\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                 "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 2 3\nf 1 3 2\nf 1 1 2\n");
    ASSERT_EQ(m.triangleCount(), 6u);
    TopologyReport r = analyseTopology(m.meshes[0], m.vertices);
    EXPECT_EQ(r.faces, 6u);
    EXPECT_GE(r.duplicatedFaces, 2u);
}

TEST(MeshProcessing, ClosedCubeTopology) {
    auto m = obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
                 "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n");
    TopologyReport r = analyseTopology(m.meshes[0], m.vertices);
    EXPECT_EQ(r.faces, 12u);
    EXPECT_EQ(r.vertices, 8u);  // welded by position although normals split them
    EXPECT_EQ(r.boundaryEdges, 0u);
    EXPECT_EQ(r.components, 1u);
    EXPECT_EQ(r.duplicatedFaces, 0u);
}

TEST(MeshProcessing, WeldAndDropDegenerate) {
    auto m = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nv 2 0 0\nf 1 2 3\nf 4 2 3\nf 1 2 5\n");
    EXPECT_EQ(m.triangleCount(), 3u);
    std::size_t before = m.vertexCount();
    EXPECT_GT(weldVertices(m), 0u);
    EXPECT_LT(m.vertexCount(), before);
    EXPECT_EQ(dropDegenerateTriangles(m), 1u);  // 1 2 5 is collinear
    EXPECT_EQ(m.triangleCount(), 2u);
    m.validate();
}

TEST(Normals, DegenerateFacesGetNeighboursOrZ) {
    std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}};
    std::vector<std::uint32_t> t = {0, 1, 2, 0, 1, 3};
    std::vector<std::uint32_t> g = {1, 1};
    std::vector<glm::vec3> n;
    computeCornerNormals(p, t, g, SmoothingMode::Bitmask, n);
    for (auto& v : n) EXPECT_NEAR(glm::length(v), 1.0f, 1e-6f);
    EXPECT_NEAR(n[3].z, 1.0f, 1e-6f);  // degenerate face corner at a smoothed position
    EXPECT_NEAR(n[5].z, 1.0f, 1e-6f);  // lone corner of the degenerate face: +Z fallback
}
