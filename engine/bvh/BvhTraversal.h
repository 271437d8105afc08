#pragma once
// Rays through the GPU layout (BvhLayout.h), on the CPU: the reference the traversal
// shader is checked against, written as that shader runs. One node fetch tests both child
// boxes; the nearer child is entered first and the farther one waits on an explicit stack
// of kMaxDepth entries with its entry distance (so it is dropped once a closer hit is
// known); a leaf whose box the ray enters is tested at once.
//
//     rtgi::bvh::occluded(tree.view(), origin, dir, 1e-4f, radius);       // any hit
//     if (auto h = rtgi::bvh::intersect(scene.view(), origin, dir, 0.0f, INFINITY))
//         use(h->t, h->triangle, h->instance);                            // closest hit
//
// Conventions are ReferenceScene's: the segment origin + t * dir, t in [tnear, tfar]; dir
// need not be unit length and t is in units of |dir|; triangles are two-sided; a
// degenerate triangle is never hit. The triangle test is watertight (each edge's sign is
// computed from its two vertices alone, so the two triangles beside an edge agree on which
// side the ray passes and none slips between them), and the box test widens its far
// distance by a few ulps, so that a flat box (a floor's leaf) is never missed by rounding.
// A NaN ray hits nothing; nothing here makes a NaN from finite input.
#include <cstdint>
#include <optional>
#include <span>

#include "bvh/BvhLayout.h"

namespace rtgi::bvh {

// One tree and its triangles (MeshBvh::view).
struct MeshView {
    std::span<const BvhNode> nodes;
    std::span<const BvhTriangle> triangles;
};

// Two levels, as the shader binds them (BvhScene::view).
struct SceneView {
    std::span<const BvhNode> topNodes;
    std::span<const BvhInstance> instances;
    std::span<const BvhNode> nodes;
    std::span<const BvhTriangle> triangles;
};

struct BvhHit {
    float t = 0.0f;
    std::uint32_t triangle = 0;   // BvhTriangle::id: the index in the mesh's index array / 3
    std::uint32_t instance = 0;   // BvhInstance::id; 0 for a MeshView
};

bool occluded(const MeshView& mesh, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar);
std::optional<BvhHit> intersect(const MeshView& mesh, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar);

bool occluded(const SceneView& scene, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar);
std::optional<BvhHit> intersect(const SceneView& scene, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar);

} // namespace rtgi::bvh
