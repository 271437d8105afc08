#pragma once
// CPU-side triangle meshes in the layout the renderer uploads, and generators for the
// shapes the built-in scenes are made of.
//
//     MeshData box = makeBox({2, 1, 2});
//     MeshData floor = makePlane(20, 20, 4);
//     box.append(makeSphere(0.5f, 24, 16), glm::translate(glm::mat4(1), {0, 1, 0}));
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "model/C3DModel.h"   // rtgi::Vertex: the 32-byte layout every static pass reads

namespace rtgi {

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;   // triangles, counter-clockwise front faces

    std::size_t triangleCount() const { return indices.size() / 3; }
    // Appends another mesh transformed by `transform` (normals by its inverse transpose).
    void append(const MeshData& other, const glm::mat4& transform = glm::mat4(1.0f));
};

MeshData makeBox(const glm::vec3& size);                        // centred at the origin
MeshData makePlane(float sizeX, float sizeZ, int tiles);        // y = 0, facing +y
MeshData makeSphere(float radius, int segments, int rings);
MeshData makeCylinder(float radius, float height, int segments); // base at y = 0, capped

} // namespace rtgi
