#pragma once
// Orders render arrays for the rasterizer (meshoptimizer): what a GPU mesh is built from.
//
//     rtgi::RenderArrays a = model.renderArrays();
//     rtgi::MeshOptimizationReport r = rtgi::optimizeForRasterizer(a, model.sourceName);
//     // r.verticesAfter <= r.verticesBefore; r.after.acmr <= r.before.acmr, as a rule
//
// Three steps, each keeping every triangle (the same three corners, the same winding, in
// the same draw range, so every material keeps its triangles):
//   1. weld: vertices whose 32 bytes agree (position, normal and uv bit for bit) become one,
//      so a corner that triangles share is shaded once; vertices no triangle uses go;
//   2. vertex-cache order, per draw range: triangles reordered so that a corner's next use
//      follows soon after its last (fewer vertex-shader runs per triangle, ACMR);
//   3. vertex-fetch order over all ranges: vertices renumbered in order of first use, so
//      the vertex fetch reads memory forwards.
// No overdraw order (meshopt_optimizeOverdraw): it puts outward-facing clusters first,
// which suits an object seen from outside; seen from inside, as the benchmark walks Sponza
// and Sibenik, it made the G-buffer pass slower on llvmpipe (Sponza +12-16 %, Sibenik +2 %
// against the file's order, measured pairwise with rtgi-bench MeshOrder/).
// Positions, normals and uvs are copied, never changed: a picture drawn from the result
// differs from one drawn from the input only where two triangles of one range cover the
// same pixel at the same depth.
//
// Only the GPU copy is reordered: loaders and rtgi-convert keep the file's order.
#include <cstddef>
#include <string>

#include "model/C3DModel.h"

namespace rtgi {

// meshoptimizer's simulated post-transform cache (16 entries, FIFO, as its analyser models
// a typical GPU): ACMR = vertex-shader runs per triangle (0.5 at best on a regular grid,
// 3 without reuse), ATVR = runs per vertex in the buffer (1 at best).
struct VertexCacheStats {
    double acmr = 0.0;
    double atvr = 0.0;
};
VertexCacheStats analyseVertexCache(const RenderArrays& arrays);

struct MeshOptimizationReport {
    std::size_t verticesBefore = 0, verticesAfter = 0;
    VertexCacheStats before, after;
};

// Reorders `arrays` in place (ranges keep their firstIndex and indexCount). Throws
// rtgi::Error naming `name` when an index or a range points outside the arrays. Empty
// arrays stay empty.
MeshOptimizationReport optimizeForRasterizer(RenderArrays& arrays, const std::string& name);

} // namespace rtgi
