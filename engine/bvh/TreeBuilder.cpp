#include "bvh/TreeBuilder.h"

#include <embree3/rtcore.h>
#include <embree3/rtcore_builder.h>

#include <algorithm>
#include <memory>
#include <limits>
#include <numeric>

#include "core/Error.h"

namespace rtgi::bvh {
namespace {

// One device for every build: creating one starts Embree's thread pool, which costs more
// than a top-level build. Embree allows concurrent builds on one device.
RTCDevice sharedDevice() {
    struct Holder {
        RTCDevice device = rtcNewDevice(nullptr);
        ~Holder() {
            if (device) rtcReleaseDevice(device);
        }
    };
    static Holder holder;
    return holder.device;
}

// What Embree's callbacks build: nodes and leaves in Embree's thread-local memory, read
// once by flatten() and freed with the RTCBVH.
struct TempNode {
    bool leaf = false;
    std::uint32_t count = 0;             // leaf: primitives
    const std::uint32_t* prims = nullptr;
    TempNode* child[2]{nullptr, nullptr};
    Box box[2];
};

void* createNode(RTCThreadLocalAllocator alloc, unsigned int childCount, void*) {
    if (childCount > 2) return nullptr;
    return new (rtcThreadLocalAlloc(alloc, sizeof(TempNode), alignof(TempNode))) TempNode{};
}

void setChildren(void* node, void** children, unsigned int count, void*) {
    auto* n = static_cast<TempNode*>(node);
    for (unsigned i = 0; i < count && i < 2; ++i) n->child[i] = static_cast<TempNode*>(children[i]);
}

void setBounds(void* node, const RTCBounds** bounds, unsigned int count, void*) {
    auto* n = static_cast<TempNode*>(node);
    for (unsigned i = 0; i < count && i < 2; ++i)
        n->box[i] = {{bounds[i]->lower_x, bounds[i]->lower_y, bounds[i]->lower_z},
                     {bounds[i]->upper_x, bounds[i]->upper_y, bounds[i]->upper_z}};
}

void* createLeaf(RTCThreadLocalAllocator alloc, const RTCBuildPrimitive* prims, size_t count, void*) {
    auto* ids = static_cast<std::uint32_t*>(rtcThreadLocalAlloc(alloc, sizeof(std::uint32_t) * std::max<size_t>(count, 1), 4));
    for (size_t i = 0; i < count; ++i) ids[i] = prims[i].primID;
    auto* leaf = new (rtcThreadLocalAlloc(alloc, sizeof(TempNode), alignof(TempNode))) TempNode{};
    leaf->leaf = true;
    leaf->count = std::uint32_t(count);
    leaf->prims = ids;
    return leaf;
}

struct Flattener {
    BuiltTree& out;
    const std::string& who;

    void child(std::uint32_t at, int side, const TempNode* c, const Box& box, std::uint32_t depth) {
        std::uint32_t link = 0, count = 0;
        if (c->leaf) {
            link = leafLink(std::uint32_t(out.order.size()));
            count = c->count;
            out.order.insert(out.order.end(), c->prims, c->prims + c->count);
        } else {
            link = inner(c, depth + 1);
        }
        BvhNode& n = out.nodes[at];   // after the recursion: the vector may have grown
        (side == 0 ? n.leftMin : n.rightMin) = box.min;
        (side == 0 ? n.leftMax : n.rightMax) = box.max;
        (side == 0 ? n.leftLink : n.rightLink) = link;
        (side == 0 ? n.leftCount : n.rightCount) = count;
    }

    std::uint32_t inner(const TempNode* n, std::uint32_t depth) {
        if (depth > kMaxDepth)
            throw Error(who, "BVH deeper than " + std::to_string(kMaxDepth) + " levels");
        out.depth = std::max(out.depth, depth);
        const auto at = std::uint32_t(out.nodes.size());
        out.nodes.emplace_back();
        for (int side = 0; side < 2; ++side)
            if (n->child[side]) child(at, side, n->child[side], n->box[side], depth);
        return at;
    }
};

} // namespace

BuiltTree buildTree(std::span<const Box> boxes, const TreeSettings& settings, const std::string& who) {
    BuiltTree out;
    if (boxes.size() >= kLeafBit) throw Error(who, std::to_string(boxes.size()) + " primitives are more than a BVH link can name");
    if (boxes.empty()) {
        out.nodes.emplace_back();
        return out;
    }
    RTCDevice device = sharedDevice();
    if (!device) throw Error(who, "rtcNewDevice failed (embree error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");

    std::vector<RTCBuildPrimitive> prims(boxes.size());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const Box& b = boxes[i];
        prims[i] = {b.min.x, b.min.y, b.min.z, 0u, b.max.x, b.max.y, b.max.z, std::uint32_t(i)};
    }
    std::unique_ptr<RTCBVHTy, void (*)(RTCBVH)> bvh(rtcNewBVH(device), rtcReleaseBVH);
    RTCBuildArguments args = rtcDefaultBuildArguments();
    // MEDIUM: binned SAH without spatial splits. HIGH would split triangles across
    // leaves, and a triangle must live in exactly one leaf for refit and for the layout.
    args.buildQuality = RTC_BUILD_QUALITY_MEDIUM;
    args.maxBranchingFactor = 2;
    args.maxDepth = kMaxDepth - 1;
    args.minLeafSize = 1;
    args.maxLeafSize = std::min<std::uint32_t>(settings.maxLeafSize, RTC_BUILD_MAX_PRIMITIVES_PER_LEAF);
    args.traversalCost = settings.traversalCost;
    args.intersectionCost = settings.intersectionCost;
    args.bvh = bvh.get();
    args.primitives = prims.data();
    args.primitiveCount = prims.size();
    args.primitiveArrayCapacity = prims.size();
    args.createNode = createNode;
    args.setNodeChildren = setChildren;
    args.setNodeBounds = setBounds;
    args.createLeaf = createLeaf;
    auto* root = static_cast<TempNode*>(rtcBuildBVH(&args));
    if (!root) throw Error(who, "rtcBuildBVH failed (embree error " + std::to_string(int(rtcGetDeviceError(device))) + ")");

    Flattener f{out, who};
    if (root->leaf) {
        // One leaf for everything: the layout still needs a root node to hold its box.
        Box all{boxes[0].min, boxes[0].max};
        for (const Box& b : boxes) all.min = glm::min(all.min, b.min), all.max = glm::max(all.max, b.max);
        out.nodes.emplace_back();
        f.child(0, 0, root, all, 1);
    } else {
        f.inner(root, 1);
    }
    if (out.order.size() != boxes.size())
        throw Error(who, "rtcBuildBVH placed " + std::to_string(out.order.size()) + " of " + std::to_string(boxes.size()) + " primitives");
    return out;
}

namespace {

struct MedianBuilder {
    std::span<const Box> boxes;
    BuiltTree& out;

    Box boxOf(std::uint32_t begin, std::uint32_t end) const {
        Box b = boxes[out.order[begin]];
        for (std::uint32_t i = begin + 1; i < end; ++i)
            b.min = glm::min(b.min, boxes[out.order[i]].min), b.max = glm::max(b.max, boxes[out.order[i]].max);
        return b;
    }

    // The child holding order[begin, end): a leaf of one box, or an inner node.
    void child(std::uint32_t at, int side, std::uint32_t begin, std::uint32_t end, std::uint32_t depth) {
        const Box box = boxOf(begin, end);
        const bool leaf = end - begin == 1;
        const std::uint32_t link = leaf ? leafLink(begin) : inner(begin, end, depth + 1);
        BvhNode& n = out.nodes[at];
        (side == 0 ? n.leftMin : n.rightMin) = box.min;
        (side == 0 ? n.leftMax : n.rightMax) = box.max;
        (side == 0 ? n.leftLink : n.rightLink) = link;
        (side == 0 ? n.leftCount : n.rightCount) = leaf ? 1u : 0u;
    }

    std::uint32_t inner(std::uint32_t begin, std::uint32_t end, std::uint32_t depth) {
        out.depth = std::max(out.depth, depth);
        const auto at = std::uint32_t(out.nodes.size());
        out.nodes.emplace_back();
        glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
        auto centre = [&](std::uint32_t i) { return boxes[i].min + boxes[i].max; };
        for (std::uint32_t i = begin; i < end; ++i) lo = glm::min(lo, centre(out.order[i])), hi = glm::max(hi, centre(out.order[i]));
        const glm::vec3 extent = hi - lo;
        const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
        const std::uint32_t mid = begin + (end - begin) / 2;
        std::nth_element(out.order.begin() + begin, out.order.begin() + mid, out.order.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) { return centre(a)[axis] < centre(b)[axis]; });
        child(at, 0, begin, mid, depth);
        child(at, 1, mid, end, depth);
        return at;
    }
};

} // namespace

BuiltTree buildMedianTree(std::span<const Box> boxes) {
    BuiltTree out;
    out.order.resize(boxes.size());
    std::iota(out.order.begin(), out.order.end(), 0u);
    if (boxes.size() <= 1) {
        out.nodes.emplace_back();
        if (boxes.size() == 1) MedianBuilder{boxes, out}.child(0, 0, 0, 1, 1);
        return out;
    }
    MedianBuilder{boxes, out}.inner(0, std::uint32_t(boxes.size()), 1);
    return out;
}

} // namespace rtgi::bvh
