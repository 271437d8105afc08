#include "model/MeshOptimization.h"

#include <algorithm>
#include <vector>

#include <meshoptimizer.h>

#include "core/Error.h"

namespace rtgi {

namespace {

constexpr unsigned kCacheSize = 16;

void check(const RenderArrays& a, const std::string& name) {
    for (std::size_t i = 0; i < a.indices.size(); ++i)
        if (a.indices[i] >= a.vertices.size())
            throw Error(name, "index " + std::to_string(i) + " is " + std::to_string(a.indices[i]) + ", past the " +
                                  std::to_string(a.vertices.size()) + " vertices");
    std::vector<DrawRange> ranges = a.ranges;
    std::sort(ranges.begin(), ranges.end(),
              [](const DrawRange& x, const DrawRange& y) { return x.firstIndex < y.firstIndex; });
    std::size_t end = 0;
    for (const DrawRange& r : ranges) {
        const std::string where = "draw range at index " + std::to_string(r.firstIndex);
        if (r.indexCount % 3) throw Error(name, where + " holds a partial triangle");
        if (std::size_t(r.firstIndex) + r.indexCount > a.indices.size()) throw Error(name, where + " ends past the indices");
        if (r.indexCount && r.firstIndex < end) throw Error(name, where + " overlaps the range before it");
        if (r.indexCount) end = std::size_t(r.firstIndex) + r.indexCount;
    }
}

} // namespace

VertexCacheStats analyseVertexCache(const RenderArrays& arrays) {
    if (arrays.indices.empty() || arrays.vertices.empty()) return {};
    const meshopt_VertexCacheStatistics s =
        meshopt_analyzeVertexCache(arrays.indices.data(), arrays.indices.size(), arrays.vertices.size(), kCacheSize, 0, 0);
    return {s.acmr, s.atvr};
}

MeshOptimizationReport optimizeForRasterizer(RenderArrays& a, const std::string& name) {
    check(a, name);
    MeshOptimizationReport report;
    report.verticesBefore = a.vertices.size();
    report.before = analyseVertexCache(a);
    if (a.indices.empty()) {
        // Nothing is drawn, so no vertex is used.
        a.vertices.clear();
        return report;
    }

    // 1. Weld. The remap sends every vertex to the first of its equals and drops unused ones.
    std::vector<unsigned> remap(a.vertices.size());
    const std::size_t unique = meshopt_generateVertexRemap(remap.data(), a.indices.data(), a.indices.size(),
                                                           a.vertices.data(), a.vertices.size(), sizeof(Vertex));
    std::vector<Vertex> welded(unique);
    meshopt_remapVertexBuffer(welded.data(), a.vertices.data(), a.vertices.size(), sizeof(Vertex), remap.data());
    meshopt_remapIndexBuffer(a.indices.data(), a.indices.data(), a.indices.size(), remap.data());
    a.vertices = std::move(welded);

    // 2. Inside each range: triangles never move between materials.
    std::vector<unsigned> scratch;
    for (const DrawRange& r : a.ranges) {
        if (!r.indexCount) continue;
        unsigned* range = a.indices.data() + r.firstIndex;
        scratch.assign(range, range + r.indexCount);
        meshopt_optimizeVertexCache(range, scratch.data(), r.indexCount, a.vertices.size());
    }

    // 3. Renumber in order of first use over the whole index buffer, as it is drawn.
    const std::size_t used = meshopt_optimizeVertexFetchRemap(remap.data(), a.indices.data(), a.indices.size(),
                                                              a.vertices.size());
    std::vector<Vertex> fetched(used);
    meshopt_remapVertexBuffer(fetched.data(), a.vertices.data(), a.vertices.size(), sizeof(Vertex), remap.data());
    meshopt_remapIndexBuffer(a.indices.data(), a.indices.data(), a.indices.size(), remap.data());
    a.vertices = std::move(fetched);

    report.verticesAfter = a.vertices.size();
    report.after = analyseVertexCache(a);
    return report;
}

} // namespace rtgi
