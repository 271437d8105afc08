#pragma once
// The BVH as the GPU reads it: three arrays a GLSL shader binds as std430 storage buffers
// and walks with an explicit stack (BvhTraversal.h is the CPU copy of that walk).
//
//     nodes[]      BvhNode      64 bytes   every mesh's tree, one after another (BvhScene.h)
//     triangles[]  BvhTriangle  40 bytes   every mesh's triangles, in the order its leaves name them
//     topNodes[]   BvhNode      64 bytes   the top level over the instances, rebuilt every frame
//     instances[]  BvhInstance  64 bytes   in the order the top level's leaves name them
//
// One node holds the boxes of both its children, so a step of the walk fetches one node and
// tests two boxes, and a leaf costs no node of its own: a tree over L leaves has L - 1
// nodes (one at least: a root whose second child is an empty leaf when the mesh fits one
// leaf or has no triangles). Nodes are stored parents first (every child index is above its
// parent's), which is what lets a refit run over the array backwards.
//
// BvhNode, byte by byte (GLSL: struct BvhNode { vec3 leftMin; uint leftLink; vec3 leftMax;
// uint leftCount; vec3 rightMin; uint rightLink; vec3 rightMax; uint rightCount; }; std430
// puts each uint in the fourth word of the vec3 before it, so the C++ and GLSL offsets match):
//      0  float[3] leftMin     box of the left child
//     12  uint     leftLink    bit 31 set: a leaf, bits 0..30 its first triangle (or
//                              instance, in topNodes); clear: the index of the child node
//     16  float[3] leftMax
//     28  uint     leftCount   a leaf's triangle (instance) count, 0 for an empty leaf;
//                              0 for an inner child
//     32  float[3] rightMin    the same four for the right child
//     44  uint     rightLink
//     48  float[3] rightMax
//     60  uint     rightCount
// An empty leaf's box is the point (0, 0, 0): a ray may enter it and finds nothing there.
// Links are relative to the tree's own first node and first triangle; a BvhInstance says
// where its mesh's tree starts in the shared arrays.
//
// BvhTriangle (GLSL: struct BvhTriangle { float p[9]; uint id; }; stride 40):
//      0  float[9] v0.xyz, v1.xyz, v2.xyz   object-space positions, as the mesh winds them
//     36  uint     id                        the triangle's index in the mesh's index array
// Positions are stored, not indices: a leaf's triangles are read in one run of memory
// without a second fetch through an index buffer. 40 + 64 / (triangles a leaf) bytes a
// triangle in all; Sponza measures about 55 (tests/bvh print it).
//
// BvhInstance (GLSL: struct BvhInstance { vec4 worldToObject[3]; uint firstNode;
// uint firstTriangle; uint mesh; uint id; }; stride 64):
//      0  float[12] worldToObject  rows of the 3 x 4 affine inverse of the instance's
//                                  object-to-world transform: p_object.x = dot(row0, vec4(p, 1))
//     48  uint      firstNode      where the mesh's tree starts in nodes[]
//     52  uint      firstTriangle  where its triangles start in triangles[]
//     56  uint      mesh           the mesh's index in the BvhScene
//     60  uint      id             the instance's index as the caller listed it
// The ray goes into object space, not the mesh into world space: an affine map keeps the
// ray's parameter, so a hit's t means the same in both spaces and no rescale is needed.
#include <cstddef>
#include <cstdint>

#include <glm/glm.hpp>

namespace rtgi::bvh {

inline constexpr std::uint32_t kLeafBit = 0x80000000u;
// The walk's stack holds at most one entry a level; builds deeper than this are refused.
inline constexpr std::uint32_t kMaxDepth = 64;

struct BvhNode {
    glm::vec3 leftMin{0.0f};
    std::uint32_t leftLink = kLeafBit;
    glm::vec3 leftMax{0.0f};
    std::uint32_t leftCount = 0;
    glm::vec3 rightMin{0.0f};
    std::uint32_t rightLink = kLeafBit;
    glm::vec3 rightMax{0.0f};
    std::uint32_t rightCount = 0;
};
static_assert(sizeof(BvhNode) == 64);
static_assert(offsetof(BvhNode, leftLink) == 12 && offsetof(BvhNode, leftMax) == 16);
static_assert(offsetof(BvhNode, leftCount) == 28 && offsetof(BvhNode, rightMin) == 32);
static_assert(offsetof(BvhNode, rightLink) == 44 && offsetof(BvhNode, rightMax) == 48);
static_assert(offsetof(BvhNode, rightCount) == 60);

struct BvhTriangle {
    glm::vec3 v0{0.0f}, v1{0.0f}, v2{0.0f};
    std::uint32_t id = 0;
};
static_assert(sizeof(BvhTriangle) == 40);
static_assert(offsetof(BvhTriangle, v1) == 12 && offsetof(BvhTriangle, v2) == 24 && offsetof(BvhTriangle, id) == 36);

struct BvhInstance {
    glm::vec4 worldToObject[3]{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    std::uint32_t firstNode = 0;
    std::uint32_t firstTriangle = 0;
    std::uint32_t mesh = 0;
    std::uint32_t id = 0;
};
static_assert(sizeof(BvhInstance) == 64);
static_assert(offsetof(BvhInstance, firstNode) == 48 && offsetof(BvhInstance, id) == 60);

inline bool isLeaf(std::uint32_t link) { return (link & kLeafBit) != 0; }
inline std::uint32_t leafFirst(std::uint32_t link) { return link & ~kLeafBit; }
inline std::uint32_t leafLink(std::uint32_t first) { return first | kLeafBit; }

} // namespace rtgi::bvh
