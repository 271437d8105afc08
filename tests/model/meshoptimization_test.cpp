// The rasterizer order of GPU meshes (model/MeshOptimization.h): every draw range keeps
// exactly its triangles, corners bit for bit and winding intact; welding removes what it
// promises; the vertex cache does better; bad arrays are refused with their name.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <vector>

#include "TestData.h"
#include "core/Error.h"
#include "model/MeshOptimization.h"
#include "model/ModelFactory.h"

using namespace rtgi;

namespace {

// A corner as its 32 bytes, so "the same triangle" means bit-identical position, normal, uv.
using Corner = std::array<std::uint32_t, 8>;
using Triangle = std::array<Corner, 3>;

Corner corner(const Vertex& v) {
    Corner c;
    std::memcpy(c.data(), &v, sizeof(Vertex));
    return c;
}

// One range's triangles as a sorted list, each rotated (not mirrored: winding counts) to
// start at its least corner, so the list does not depend on triangle or vertex order.
std::vector<Triangle> triangles(const RenderArrays& a, const DrawRange& r) {
    std::vector<Triangle> out;
    for (std::uint32_t t = r.firstIndex; t + 3 <= r.firstIndex + r.indexCount; t += 3) {
        Triangle tri{corner(a.vertices[a.indices[t]]), corner(a.vertices[a.indices[t + 1]]),
                     corner(a.vertices[a.indices[t + 2]])};
        const auto least = std::min_element(tri.begin(), tri.end()) - tri.begin();
        std::rotate(tri.begin(), tri.begin() + least, tri.end());
        out.push_back(tri);
    }
    std::sort(out.begin(), out.end());
    return out;
}

void expectSameTriangles(const RenderArrays& before, const RenderArrays& after) {
    ASSERT_EQ(before.ranges.size(), after.ranges.size());
    for (std::size_t i = 0; i < before.ranges.size(); ++i) {
        const DrawRange &b = before.ranges[i], &a = after.ranges[i];
        EXPECT_EQ(a.firstIndex, b.firstIndex) << "range " << i;
        EXPECT_EQ(a.indexCount, b.indexCount) << "range " << i;
        EXPECT_EQ(a.material, b.material) << "range " << i;
        EXPECT_TRUE(triangles(before, b) == triangles(after, a)) << "range " << i << " lost or changed a triangle";
    }
}

void expectIndicesInRangeAndAllUsed(const RenderArrays& a) {
    std::vector<bool> used(a.vertices.size());
    for (std::uint32_t i : a.indices) {
        ASSERT_LT(i, a.vertices.size());
        used[i] = true;
    }
    EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "unused vertices left in the buffer";
}

// A rows x cols grid of quads, each quad with its own four corners (nothing shared), its
// triangles in a scattered order: welding and reordering both have work to do.
RenderArrays unweldedGrid(int rows, int cols) {
    RenderArrays a;
    for (int y = 0; y < rows; ++y)
        for (int x = 0; x < cols; ++x) {
            const auto base = std::uint32_t(a.vertices.size());
            for (auto [dx, dy] : {std::pair{0, 0}, {1, 0}, {1, 1}, {0, 1}}) {
                const glm::vec2 p{float(x + dx), float(y + dy)};
                a.vertices.push_back({{p, 0.0f}, {0, 0, 1}, p * 0.1f});
            }
            for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) a.indices.push_back(base + i);
        }
    // Scatter the triangles: a fixed stride through them.
    const std::size_t n = a.indices.size() / 3;
    std::vector<std::uint32_t> scattered;
    for (std::size_t k = 0, t = 0; k < n; ++k, t = (t + 37) % n)
        for (int c = 0; c < 3; ++c) scattered.push_back(a.indices[t * 3 + std::size_t(c)]);
    a.indices = scattered;
    a.ranges = {{0, std::uint32_t(a.indices.size()), -1}};
    return a;
}

} // namespace

TEST(MeshOptimization, GridWeldsToSharedCornersAndKeepsItsTriangles) {
    const RenderArrays before = unweldedGrid(20, 30);   // 37 is prime to 1,200 triangles
    RenderArrays after = before;
    const MeshOptimizationReport r = optimizeForRasterizer(after, "grid");
    expectSameTriangles(before, after);
    expectIndicesInRangeAndAllUsed(after);
    EXPECT_EQ(r.verticesBefore, 20u * 30u * 4u);
    EXPECT_EQ(r.verticesAfter, 21u * 31u);   // every grid point once
    EXPECT_EQ(after.vertices.size(), r.verticesAfter);
    EXPECT_LT(r.after.acmr, r.before.acmr);
    EXPECT_LT(r.after.acmr, 1.0);            // a regular grid in cache order: near 0.5-0.7
    EXPECT_GE(r.after.atvr, 1.0);
    // Vertex-fetch order: vertices are numbered in order of first use.
    std::uint32_t next = 0;
    for (std::uint32_t i : after.indices) {
        ASSERT_LE(i, next);
        if (i == next) ++next;
    }
}

TEST(MeshOptimization, VerticesThatDifferInOneBitStayApart) {
    // Two triangles on one edge; the second's copy of the edge differs in normal, then uv.
    for (int differ = 0; differ < 3; ++differ) {
        RenderArrays a;
        a.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}}, {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}},
                      {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}}, {{1, 1, 0}, {0, 0, 1}, {1, 1}}};
        if (differ == 1) a.vertices[3].normal.x = std::nextafter(0.0f, 1.0f);
        if (differ == 2) a.vertices[4].uv.y = std::nextafter(1.0f, 2.0f);
        a.indices = {0, 1, 2, 3, 5, 4};
        a.ranges = {{0, 6, -1}};
        const RenderArrays before = a;
        const auto r = optimizeForRasterizer(a, "edge");
        EXPECT_EQ(r.verticesAfter, differ == 0 ? 4u : 5u) << "case " << differ;
        expectSameTriangles(before, a);
    }
}

TEST(MeshOptimization, TrianglesNeverCrossRanges) {
    // Two materials over one vertex buffer, sharing an edge: the shared corners weld, but
    // each range keeps its own triangles, and an empty range in between stays empty.
    RenderArrays a = unweldedGrid(4, 4);
    const auto half = std::uint32_t(a.indices.size() / 2);
    a.ranges = {{0, half, 0}, {half, 0, 1}, {half, std::uint32_t(a.indices.size()) - half, 2}};
    const RenderArrays before = a;
    optimizeForRasterizer(a, "two materials");
    expectSameTriangles(before, a);
    expectIndicesInRangeAndAllUsed(a);
}

TEST(MeshOptimization, EmptyAndDegenerateArrays) {
    RenderArrays empty;
    EXPECT_NO_THROW(optimizeForRasterizer(empty, "empty"));
    EXPECT_TRUE(empty.vertices.empty() && empty.indices.empty());

    RenderArrays unused;   // vertices but no triangle: nothing of them is drawn
    unused.vertices.resize(5);
    unused.ranges = {{0, 0, -1}};
    const auto r = optimizeForRasterizer(unused, "unused");
    EXPECT_EQ(r.verticesBefore, 5u);
    EXPECT_TRUE(unused.vertices.empty());

    // Repeated indices and zero-area triangles are kept (the loaders' triangle count is the
    // file's), and welding may make one of every corner.
    RenderArrays degenerate;
    degenerate.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}}, {{0, 0, 0}, {0, 0, 1}, {0, 0}},
                           {{1, 0, 0}, {0, 0, 1}, {0, 0}}, {{2, 0, 0}, {0, 0, 1}, {0, 0}}};
    degenerate.indices = {0, 0, 0, 0, 1, 1, 0, 2, 3};   // a point, a point, a line
    degenerate.ranges = {{0, 9, -1}};
    const RenderArrays before = degenerate;
    const auto d = optimizeForRasterizer(degenerate, "degenerate");
    EXPECT_EQ(d.verticesAfter, 3u);
    expectSameTriangles(before, degenerate);
    expectIndicesInRangeAndAllUsed(degenerate);
    EXPECT_TRUE(std::isfinite(d.after.acmr));
}

TEST(MeshOptimization, BadArraysAreRefusedByName) {
    RenderArrays a = unweldedGrid(1, 1);
    a.indices[4] = 99;
    try {
        optimizeForRasterizer(a, "bad.obj");
        FAIL() << "an index past the vertices was accepted";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("bad.obj"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("index 4"), std::string::npos) << e.what();
    }
    RenderArrays past = unweldedGrid(1, 1);
    past.ranges = {{3, 6, -1}};
    EXPECT_THROW(optimizeForRasterizer(past, "past"), Error);
    RenderArrays partial = unweldedGrid(1, 1);
    partial.ranges = {{0, 4, -1}};
    EXPECT_THROW(optimizeForRasterizer(partial, "partial"), Error);
    RenderArrays overlap = unweldedGrid(1, 1);
    overlap.ranges = {{0, 6, -1}, {3, 3, -1}};
    EXPECT_THROW(optimizeForRasterizer(overlap, "overlap"), Error);
}

TEST(MeshOptimization, SecondPassChangesNoCount) {
    RenderArrays a = unweldedGrid(8, 8);
    const auto first = optimizeForRasterizer(a, "grid");
    const RenderArrays once = a;
    const auto second = optimizeForRasterizer(a, "grid");
    EXPECT_EQ(second.verticesBefore, first.verticesAfter);
    EXPECT_EQ(second.verticesAfter, first.verticesAfter);
    expectSameTriangles(once, a);
}

// The real scenes: per material the same triangles, fewer vertices, a better cache.
// Counts are printed for the record (docs/benchmarks.md quotes them).
void checkScene(const std::filesystem::path& path) {
    const C3DModel model = loadModel(path);
    const RenderArrays before = model.renderArrays();
    RenderArrays after = before;
    const MeshOptimizationReport r = optimizeForRasterizer(after, path.filename().string());
    std::printf("%s: %zu -> %zu vertices for %zu triangles; ACMR %.3f -> %.3f, ATVR %.3f -> %.3f\n",
                path.filename().string().c_str(), r.verticesBefore, r.verticesAfter, before.indices.size() / 3,
                r.before.acmr, r.after.acmr, r.before.atvr, r.after.atvr);
    expectSameTriangles(before, after);
    expectIndicesInRangeAndAllUsed(after);
    EXPECT_LT(r.verticesAfter, r.verticesBefore);   // both scenes repeat some corners bit for bit
    EXPECT_LT(r.after.acmr, r.before.acmr);
    EXPECT_LT(r.after.atvr, r.before.atvr);
}

TEST(MeshOptimization, Sponza) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    checkScene(path);
}

TEST(MeshOptimization, Sibenik3ds) {
    RTGI_REQUIRE_SCENE(path, "sibenik-3ds/sibenik.3DS");
    checkScene(path);
}
