#pragma once
// The two levels together: every mesh's tree in one node array and one triangle array
// (what the shader binds), and the top level over the instances, rebuilt every frame.
//
//     rtgi::bvh::BvhScene scene;
//     std::uint32_t room = scene.addMesh(MeshBvh::build(roomPositions, roomIndices, "room"));
//     std::uint32_t hero = scene.addMesh(MeshBvh::build(pose0, heroIndices, "sydney.md2"));
//     // every frame:
//     scene.refitMesh(hero, interpolatedPositions, heroIndices);   // an MD2 mesh's new pose
//     scene.buildTopLevel({{room, glm::mat4(1)}, {hero, heroNode.worldTransform()}});
//     rtgi::bvh::occluded(scene.view(), origin, dir, tnear, tfar);
//
// An instance is a mesh and its object-to-world transform. buildTopLevel() computes each
// instance's world box from its mesh's root box and the transform, builds a tree over those
// boxes (rtcBuildBVH, one instance a leaf) and stores the instances in leaf order with the
// inverse transform (BvhLayout.h). Moving an entity costs its transform and this rebuild;
// its mesh's tree is untouched. Two instances of one animated mesh at different frames need
// two meshes, since a mesh has one pose.
//
// Throws rtgi::Error on an instance naming a mesh that does not exist, or whose transform
// is not finite or not invertible (a zero scale: a ray could not be taken into its space);
// the error names the instance. The scene keeps its previous top level then. Instances of
// a mesh without triangles are left out of the top level.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bvh/BvhLayout.h"
#include "bvh/Box.h"
#include "bvh/BvhTraversal.h"
#include "bvh/MeshBvh.h"

namespace rtgi::bvh {

struct InstanceDesc {
    std::uint32_t mesh = 0;
    glm::mat4 objectToWorld{1.0f};
};

class BvhScene {
public:
    // Copies the tree into the shared arrays; returns the mesh's index.
    std::uint32_t addMesh(const MeshBvh& mesh);
    // MeshBvh::refit in place, for mesh `mesh` (same errors, before anything changes).
    void refitMesh(std::uint32_t mesh, std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices);
    void buildTopLevel(std::span<const InstanceDesc> instances);

    SceneView view() const { return {topNodes_, instances_, nodes_, triangles_}; }
    const std::vector<BvhNode>& nodes() const { return nodes_; }
    const std::vector<BvhTriangle>& triangles() const { return triangles_; }
    const std::vector<BvhNode>& topNodes() const { return topNodes_; }
    const std::vector<BvhInstance>& instances() const { return instances_; }
    std::uint32_t meshCount() const { return std::uint32_t(meshes_.size()); }
    MeshView meshView(std::uint32_t mesh) const;
    std::size_t bytes() const;   // all four arrays

private:
    struct Range {
        std::uint32_t firstNode, nodeCount, firstTriangle, triangleCount;
        std::string name;
    };
    std::vector<Range> meshes_;
    std::vector<BvhNode> nodes_, topNodes_;
    std::vector<BvhTriangle> triangles_;
    std::vector<BvhInstance> instances_;
};

// Whether buildTopLevel takes an instance with this transform: every entry finite, a nonzero
// linear part and a finite inverse (a ray can be taken into the instance's space). Callers
// that would rather leave such an instance out than be refused ask this first.
bool traceableTransform(const glm::mat4& objectToWorld);

// The box a tree's root encloses (its empty leaves left out); min > max when it has no
// triangles.
Box rootBox(std::span<const BvhNode> nodes);

} // namespace rtgi::bvh
