#pragma once
// Private to rtgi_bvh (and rtgi-bench, which times its two builders): Embree's
// rtcBuildBVH over a list of primitive boxes, flattened into BvhNodes (BvhLayout.h).
// MeshBvh builds its tree over triangles with it, BvhScene its top level over instances.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bvh/BvhLayout.h"
#include "bvh/Box.h"

namespace rtgi::bvh {

struct TreeSettings {
    // Embree's SAH weights: a larger traversal cost makes larger leaves, fewer nodes.
    float traversalCost = 1.0f;
    float intersectionCost = 1.0f;
    std::uint32_t maxLeafSize = 8;
};

struct BuiltTree {
    std::vector<BvhNode> nodes;        // parents first; nodes[0] is the root
    std::vector<std::uint32_t> order;  // the primitive each leaf slot names, leaves in node order
    std::uint32_t depth = 1;           // levels of nodes, the root's included
};

// Throws rtgi::Error naming `who` when Embree fails or the tree is deeper than kMaxDepth.
// No boxes: one root with two empty leaves.
BuiltTree buildTree(std::span<const Box> boxes, const TreeSettings& settings, const std::string& who);

// Our own quick builder for a few boxes (a top level): halves at the median centroid along
// the widest axis of the centroids, down to leaves of one box. No SAH, no threads, no
// Embree call; depth ceil(log2(count)) + 1. Nine times faster than rtcBuildBVH on 64
// boxes, with a worse tree: kept as the measured alternative (rtgi-bench
// BvhTopLevelTree), BvhScene.cpp says why the top level uses rtcBuildBVH.
BuiltTree buildMedianTree(std::span<const Box> boxes);

} // namespace rtgi::bvh
