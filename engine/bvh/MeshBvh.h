#pragma once
// One mesh's tree (the bottom level): built once from positions and indices, refitted
// when the positions move and the triangles stay (an MD2 mesh every frame).
//
//     rtgi::bvh::MeshBvh tree = rtgi::bvh::MeshBvh::build(positions, indices, "sponza.obj");
//     tree.nodes();                  // BvhNode array, root first (BvhLayout.h)
//     tree.triangles();              // BvhTriangle array in leaf order; .id = index / 3
//     tree.bytesPerTriangle();       // nodes and triangles together
//     tree.refit(moved, indices);    // same indices as the build, new positions
//     rtgi::bvh::occluded(tree.view(), origin, dir, 0.0f, 1.0f);   // BvhTraversal.h
//
// The build is Embree's rtcBuildBVH (binned SAH, MEDIUM quality) into our own layout; it
// runs on Embree's threads and may be called from any thread. A refit keeps the tree's
// shape and recomputes every box from the new positions: as exact as a rebuild, though a
// mesh that deforms far from its build pose is traced slower through it.
//
// Input rules: positions and indices as ReferenceScene takes them (3 indices a triangle,
// each below the vertex count). Degenerate triangles are kept (a ray never hits them);
// a non-finite coordinate of a vertex a triangle uses, an index out of range or a
// triangle count that does not match the tree's throws rtgi::Error naming the mesh and
// what is wrong, before anything changes. No triangles: a valid empty tree (one root,
// two empty leaves) that every ray misses.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bvh/BvhLayout.h"
#include "bvh/BvhTraversal.h"

namespace rtgi::bvh {

class MeshBvh {
public:
    static MeshBvh build(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                         const std::string& name = "mesh");

    void refit(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices);

    const std::vector<BvhNode>& nodes() const { return nodes_; }
    const std::vector<BvhTriangle>& triangles() const { return triangles_; }
    MeshView view() const { return {nodes_, triangles_}; }
    const std::string& name() const { return name_; }
    std::size_t triangleCount() const { return triangles_.size(); }
    std::uint32_t depth() const { return depth_; }
    std::size_t bytes() const { return nodes_.size() * sizeof(BvhNode) + triangles_.size() * sizeof(BvhTriangle); }
    double bytesPerTriangle() const { return triangles_.empty() ? 0.0 : double(bytes()) / double(triangles_.size()); }

private:
    std::string name_;
    std::vector<BvhNode> nodes_;
    std::vector<BvhTriangle> triangles_;
    std::uint32_t depth_ = 1;
};

// The refit itself, on a tree wherever it lies (BvhScene refits inside its shared arrays):
// writes every triangle's positions from `positions` through `indices` (by its id), then
// every node's boxes, last node first. Same errors as MeshBvh::refit; `who` names the mesh.
void refitTree(std::span<BvhNode> nodes, std::span<BvhTriangle> triangles, std::span<const glm::vec3> positions,
               std::span<const std::uint32_t> indices, const std::string& who);

// Throws rtgi::Error naming `who` unless every index is below the vertex count, the index
// count a multiple of 3, and every vertex a triangle uses finite.
void checkMesh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices, const std::string& who);

} // namespace rtgi::bvh
