#include "bvh/MeshBvh.h"

#include <cmath>

#include "bvh/TreeBuilder.h"
#include "core/Error.h"

namespace rtgi::bvh {
namespace {

// Leaves of up to 8 triangles, and a traversal cost that makes the SAH prefer a few
// triangles a leaf over another node. On Sponza (rtgi-bench BvhSponza*, load 1.7-3.2) a
// traversal cost of 1 gives 68 bytes a triangle (over the budget of 64), 2 gives 61, 3 gives
// 55 and 4 gives 53, while the CPU walk's occlusion rate stayed within the noise (2.3-2.4 M
// rays/s); 3 leaves room under the budget for scenes of larger triangles.
constexpr TreeSettings kMeshTree{.traversalCost = 3.0f, .intersectionCost = 1.0f, .maxLeafSize = 8};

Box triangleBox(const BvhTriangle& t) {
    return {glm::min(glm::min(t.v0, t.v1), t.v2), glm::max(glm::max(t.v0, t.v1), t.v2)};
}

void fillTriangle(BvhTriangle& t, std::span<const glm::vec3> p, std::span<const std::uint32_t> idx) {
    const std::size_t k = 3 * std::size_t(t.id);
    t.v0 = p[idx[k]];
    t.v1 = p[idx[k + 1]];
    t.v2 = p[idx[k + 2]];
}

} // namespace

void checkMesh(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices, const std::string& who) {
    if (indices.size() % 3 != 0)
        throw Error(who, "index array has " + std::to_string(indices.size()) + " entries, not a multiple of 3");
    if (indices.size() / 3 >= kLeafBit) throw Error(who, "too many triangles for a BVH link");
    for (std::size_t i = 0; i < indices.size(); ++i) {
        const std::uint32_t v = indices[i];
        if (v >= positions.size())
            throw Error(who, "triangle " + std::to_string(i / 3) + " uses vertex " + std::to_string(v) + " of " +
                                 std::to_string(positions.size()));
        const glm::vec3& p = positions[v];
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            throw Error(who, "vertex " + std::to_string(v) + " (of triangle " + std::to_string(i / 3) +
                                 ") has a non-finite coordinate (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                                 ", " + std::to_string(p.z) + ")");
    }
}

MeshBvh MeshBvh::build(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                       const std::string& name) {
    checkMesh(positions, indices, name);
    const std::size_t count = indices.size() / 3;
    std::vector<BvhTriangle> input(count);
    std::vector<Box> boxes(count);
    for (std::size_t i = 0; i < count; ++i) {
        input[i].id = std::uint32_t(i);
        fillTriangle(input[i], positions, indices);
        boxes[i] = triangleBox(input[i]);
    }
    BuiltTree tree = buildTree(boxes, kMeshTree, name);
    MeshBvh m;
    m.name_ = name;
    m.nodes_ = std::move(tree.nodes);
    m.depth_ = tree.depth;
    m.triangles_.resize(count);
    for (std::size_t i = 0; i < count; ++i) m.triangles_[i] = input[tree.order[i]];
    return m;
}

void MeshBvh::refit(std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
    refitTree(nodes_, triangles_, positions, indices, name_);
}

void refitTree(std::span<BvhNode> nodes, std::span<BvhTriangle> triangles, std::span<const glm::vec3> positions,
               std::span<const std::uint32_t> indices, const std::string& who) {
    if (indices.size() != 3 * triangles.size())
        throw Error(who, "refit with " + std::to_string(indices.size() / 3) + " triangles; the tree was built over " +
                             std::to_string(triangles.size()));
    checkMesh(positions, indices, who);
    for (BvhTriangle& t : triangles) fillTriangle(t, positions, indices);

    auto childBox = [&](std::uint32_t link, std::uint32_t count, Box& box) {
        if (isLeaf(link)) {
            if (count == 0) return;   // an empty leaf keeps its point box
            const std::uint32_t first = leafFirst(link);
            box = triangleBox(triangles[first]);
            for (std::uint32_t i = first + 1; i < first + count; ++i) {
                const Box b = triangleBox(triangles[i]);
                box.min = glm::min(box.min, b.min);
                box.max = glm::max(box.max, b.max);
            }
        } else {
            // Children come after their parent, so this one is already refitted. Only the
            // root can hold an empty leaf, and the root is no one's child.
            const BvhNode& c = nodes[link];
            box.min = glm::min(c.leftMin, c.rightMin);
            box.max = glm::max(c.leftMax, c.rightMax);
        }
    };
    for (std::size_t i = nodes.size(); i-- > 0;) {
        BvhNode& n = nodes[i];
        Box left{n.leftMin, n.leftMax}, right{n.rightMin, n.rightMax};
        childBox(n.leftLink, n.leftCount, left);
        childBox(n.rightLink, n.rightCount, right);
        n.leftMin = left.min, n.leftMax = left.max;
        n.rightMin = right.min, n.rightMax = right.max;
    }
}

} // namespace rtgi::bvh
