#pragma once
// Mesh clean-up and topology, off the load path (loaders fill flat arrays directly;
// measured: building an OpenMesh halfedge structure for Sponza costs more than parsing it).
//
//     rtgi::weldVertices(model);              // merge bit-identical vertices
//     rtgi::dropDegenerateTriangles(model);   // repeated index or zero area
//     auto t = rtgi::analyseTopology(model.meshes[0], model.vertices);  // OpenMesh
//
// Loaders never call these: a file's triangle count is what the file says.
#include <cstddef>
#include <vector>

#include "model/C3DModel.h"

namespace rtgi {

// Returns how many vertices were removed. Indices are remapped; order of first use kept.
std::size_t weldVertices(C3DModel& model);
// Returns how many triangles were removed.
std::size_t dropDegenerateTriangles(C3DModel& model);

struct TopologyReport {
    std::size_t vertices = 0;       // in the halfedge mesh, after welding by position
    std::size_t faces = 0;          // always equals the input triangle count
    std::size_t duplicatedFaces = 0;  // faces OpenMesh refused (non-manifold), re-added on copies
    std::size_t boundaryEdges = 0;
    std::size_t components = 0;
};
// Builds an OpenMesh TriMesh of one mesh with vertices welded by position. Faces that
// would make the mesh non-manifold are added on duplicated vertices, so no triangle is
// ever lost (OpenMesh's own readers do the same).
TopologyReport analyseTopology(const Mesh& mesh, const std::vector<Vertex>& vertices);

} // namespace rtgi
