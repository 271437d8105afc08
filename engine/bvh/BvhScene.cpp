#include "bvh/BvhScene.h"

#include <cmath>
#include <limits>
#include <string>

#include "bvh/TreeBuilder.h"
#include "core/Error.h"

namespace rtgi::bvh {
namespace {

// An instance a leaf: a leaf's every instance costs a walk of its own tree. rtcBuildBVH,
// not our median split (buildMedianTree): on md2-crowd's 64 instances (rtgi-bench
// BvhTopLevelTree, load 0.7, 5 repetitions) the split builds in 2.9 us against Embree's
// 26 us, but its tree costs a ray about 4.7 box tests against 3.6 (surface-area estimate);
// the 23 us are 4 % of the crowd's 0.63 ms of BVH work a frame, while every ray of every
// pixel would pay the extra box test on the GPU.
constexpr TreeSettings kTopTree{.traversalCost = 1.0f, .intersectionCost = 4.0f, .maxLeafSize = 1};

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

// The box of box b under the affine map m: the centre moves, the half extent grows by |m|.
Box transformBox(const glm::mat4& m, const Box& b) {
    const glm::vec3 centre = (b.min + b.max) * 0.5f, half = (b.max - b.min) * 0.5f;
    const glm::vec3 c = glm::vec3(m * glm::vec4(centre, 1.0f));
    const glm::mat3 a(m);
    glm::vec3 h(0.0f);
    for (int k = 0; k < 3; ++k) h += glm::abs(a[k]) * half[k];
    // The rounding of the centre and of the sums: widen by a relative few ulps, so the box
    // still holds every transformed vertex.
    const glm::vec3 slack = (glm::abs(c) + h) * 4.0f * std::numeric_limits<float>::epsilon();
    return {c - h - slack, c + h + slack};
}

} // namespace

bool traceableTransform(const glm::mat4& m) {
    return finite(m) && glm::determinant(glm::mat3(m)) != 0.0f && finite(glm::inverse(m));
}

Box rootBox(std::span<const BvhNode> nodes) {
    Box box{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(std::numeric_limits<float>::lowest())};
    if (nodes.empty()) return box;
    const BvhNode& r = nodes[0];
    if (!isLeaf(r.leftLink) || r.leftCount > 0) box = {glm::min(box.min, r.leftMin), glm::max(box.max, r.leftMax)};
    if (!isLeaf(r.rightLink) || r.rightCount > 0) box = {glm::min(box.min, r.rightMin), glm::max(box.max, r.rightMax)};
    return box;
}

std::uint32_t BvhScene::addMesh(const MeshBvh& mesh) {
    if (nodes_.size() + mesh.nodes().size() >= kLeafBit || triangles_.size() + mesh.triangles().size() >= kLeafBit)
        throw Error(mesh.name(), "the scene's BVH arrays would outgrow a 31-bit index");
    meshes_.push_back({std::uint32_t(nodes_.size()), std::uint32_t(mesh.nodes().size()), std::uint32_t(triangles_.size()),
                       std::uint32_t(mesh.triangles().size()), mesh.name()});
    nodes_.insert(nodes_.end(), mesh.nodes().begin(), mesh.nodes().end());
    triangles_.insert(triangles_.end(), mesh.triangles().begin(), mesh.triangles().end());
    return std::uint32_t(meshes_.size() - 1);
}

MeshView BvhScene::meshView(std::uint32_t mesh) const {
    const Range& r = meshes_.at(mesh);
    return {std::span(nodes_).subspan(r.firstNode, r.nodeCount), std::span(triangles_).subspan(r.firstTriangle, r.triangleCount)};
}

void BvhScene::refitMesh(std::uint32_t mesh, std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices) {
    if (mesh >= meshes_.size())
        throw Error("BvhScene", "refit of mesh " + std::to_string(mesh) + " of " + std::to_string(meshes_.size()));
    const Range& r = meshes_[mesh];
    refitTree(std::span(nodes_).subspan(r.firstNode, r.nodeCount), std::span(triangles_).subspan(r.firstTriangle, r.triangleCount),
              positions, indices, r.name);
}

void BvhScene::buildTopLevel(std::span<const InstanceDesc> instances) {
    std::vector<BvhInstance> records;
    std::vector<Box> boxes;
    records.reserve(instances.size());
    boxes.reserve(instances.size());
    for (std::size_t i = 0; i < instances.size(); ++i) {
        const InstanceDesc& d = instances[i];
        const std::string who = "BvhScene: instance " + std::to_string(i);
        if (d.mesh >= meshes_.size())
            throw Error(who, "names mesh " + std::to_string(d.mesh) + "; the scene has " + std::to_string(meshes_.size()));
        if (!finite(d.objectToWorld)) throw Error(who, "transform has a non-finite entry");
        const glm::mat4 inverse = glm::inverse(d.objectToWorld);
        if (!traceableTransform(d.objectToWorld)) throw Error(who, "transform is not invertible (a zero scale?)");
        const Range& r = meshes_[d.mesh];
        if (r.triangleCount == 0) continue;
        const glm::mat4 rows = glm::transpose(inverse);
        BvhInstance rec;
        for (int k = 0; k < 3; ++k) rec.worldToObject[k] = rows[k];
        rec.firstNode = r.firstNode;
        rec.firstTriangle = r.firstTriangle;
        rec.mesh = d.mesh;
        rec.id = std::uint32_t(i);
        records.push_back(rec);
        boxes.push_back(transformBox(d.objectToWorld, rootBox(std::span(nodes_).subspan(r.firstNode, r.nodeCount))));
    }
    BuiltTree tree = buildTree(boxes, kTopTree, "BvhScene top level");
    std::vector<BvhInstance> ordered(records.size());
    for (std::size_t i = 0; i < records.size(); ++i) ordered[i] = records[tree.order[i]];
    topNodes_ = std::move(tree.nodes);
    instances_ = std::move(ordered);
}

std::size_t BvhScene::bytes() const {
    return (nodes_.size() + topNodes_.size()) * sizeof(BvhNode) + triangles_.size() * sizeof(BvhTriangle) +
           instances_.size() * sizeof(BvhInstance);
}

} // namespace rtgi::bvh
