#include "bvh/BvhTraversal.h"

#include <algorithm>
#include <cmath>

namespace rtgi::bvh {
namespace {

struct Ray {
    glm::vec3 origin, dir, invDir;
    float tnear;
};

Ray makeRay(glm::vec3 origin, glm::vec3 dir, float tnear) {
    Ray r{origin, dir, {}, tnear};
    // A zero component would make 0 * inf = NaN in the slab test; a huge finite inverse
    // keeps the slab's answer for every box the ray could reach.
    for (int k = 0; k < 3; ++k) r.invDir[k] = 1.0f / (std::abs(dir[k]) > 1e-20f ? dir[k] : std::copysign(1e-20f, dir[k]));
    return r;
}

// 1 + 2 * gamma(3) (Ize, "Robust BVH Ray Traversal", 2013), rounded up: the rounding of
// the slab distances can put a flat box's exit a few ulps before its entry.
constexpr float kWiden = 1.0000004f;

bool enters(const Ray& r, glm::vec3 lo, glm::vec3 hi, float tfar, float& tEntry) {
    const glm::vec3 t0 = (lo - r.origin) * r.invDir, t1 = (hi - r.origin) * r.invDir;
    const glm::vec3 tn = glm::min(t0, t1), tf = glm::max(t0, t1);
    const float enter = std::max(std::max(tn.x, tn.y), std::max(tn.z, r.tnear));
    const float exit = std::min(std::min(std::min(tf.x, tf.y), tf.z) * kWiden, tfar);
    tEntry = enter;
    return enter <= exit;
}

// The signed volumes of (edge, dir) for the three edges, taken relative to the origin:
// an edge's volume depends only on its two vertices, and the neighbour's is its exact
// negative, hence watertight. Hit when all three share a sign; then the plane distance.
bool hitTriangle(const Ray& r, const BvhTriangle& tri, float tfar, float& t) {
    const glm::vec3 a = tri.v0 - r.origin, b = tri.v1 - r.origin, c = tri.v2 - r.origin;
    const float u = glm::dot(glm::cross(b, c), r.dir);
    const float v = glm::dot(glm::cross(c, a), r.dir);
    const float w = glm::dot(glm::cross(a, b), r.dir);
    if (!((u >= 0.0f && v >= 0.0f && w >= 0.0f) || (u <= 0.0f && v <= 0.0f && w <= 0.0f))) return false;
    const glm::vec3 ng = glm::cross(tri.v1 - tri.v0, tri.v2 - tri.v0);
    const float den = glm::dot(ng, r.dir);
    if (den == 0.0f) return false;   // degenerate, or the ray lies in the plane
    t = glm::dot(ng, a) / den;
    // A triangle near float's range can overflow the products; such a t is no hit.
    return t >= r.tnear && t <= tfar && std::isfinite(t);
}

struct StackEntry {
    std::uint32_t node;
    float tEntry;
};

// The walk over one tree. `leaf(first, count, tfar)` tests a leaf's primitives, shrinks
// tfar on a hit and returns true when the walk may stop (any hit found).
template <class Leaf>
bool walk(std::span<const BvhNode> nodes, const Ray& r, float& tfar, Leaf&& leaf) {
    StackEntry stack[kMaxDepth];
    std::uint32_t sp = 0, current = 0;
    for (;;) {
        const BvhNode& n = nodes[current];
        float tl = 0.0f, tr = 0.0f;
        const bool hitL = enters(r, n.leftMin, n.leftMax, tfar, tl);
        const bool hitR = enters(r, n.rightMin, n.rightMax, tfar, tr);
        const bool rightFirst = hitR && (!hitL || tr < tl);
        const std::uint32_t links[2] = {rightFirst ? n.rightLink : n.leftLink, rightFirst ? n.leftLink : n.rightLink};
        const std::uint32_t counts[2] = {rightFirst ? n.rightCount : n.leftCount, rightFirst ? n.leftCount : n.rightCount};
        const bool hits[2] = {rightFirst ? hitR : hitL, rightFirst ? hitL : hitR};
        const float entries[2] = {rightFirst ? tr : tl, rightFirst ? tl : tr};
        std::uint32_t next = kLeafBit;   // no inner child to enter yet
        for (int k = 0; k < 2; ++k) {
            if (!hits[k]) continue;
            if (isLeaf(links[k])) {
                if (leaf(leafFirst(links[k]), counts[k], tfar)) return true;
            } else if (next == kLeafBit) {
                next = links[k];
            } else if (entries[k] <= tfar) {
                stack[sp++] = {links[k], entries[k]};
            }
        }
        while (next == kLeafBit) {
            if (sp == 0) return false;
            const StackEntry e = stack[--sp];
            if (e.tEntry <= tfar) next = e.node;
        }
        current = next;
    }
}

template <bool AnyHit>
bool traceMesh(std::span<const BvhNode> nodes, std::span<const BvhTriangle> triangles, const Ray& r, float& tfar,
               std::uint32_t& triangle) {
    bool found = false;
    const bool stopped = walk(nodes, r, tfar, [&](std::uint32_t first, std::uint32_t count, float& tmax) {
        for (std::uint32_t i = first; i < first + count; ++i) {
            float t = 0.0f;
            if (hitTriangle(r, triangles[i], tmax, t)) {
                found = true;
                triangle = triangles[i].id;
                if (AnyHit) return true;
                tmax = t;
            }
        }
        return false;
    });
    return found || stopped;
}

template <bool AnyHit>
bool traceScene(const SceneView& s, const Ray& r, float& tfar, BvhHit& hit) {
    bool found = false;
    const bool stopped = walk(s.topNodes, r, tfar, [&](std::uint32_t first, std::uint32_t count, float& tmax) {
        for (std::uint32_t i = first; i < first + count; ++i) {
            const BvhInstance& inst = s.instances[i];
            const glm::vec4 o(r.origin, 1.0f), d(r.dir, 0.0f);
            const glm::vec3 lo(glm::dot(inst.worldToObject[0], o), glm::dot(inst.worldToObject[1], o),
                               glm::dot(inst.worldToObject[2], o));
            const glm::vec3 ld(glm::dot(inst.worldToObject[0], d), glm::dot(inst.worldToObject[1], d),
                               glm::dot(inst.worldToObject[2], d));
            const Ray local = makeRay(lo, ld, r.tnear);
            std::uint32_t triangle = 0;
            if (traceMesh<AnyHit>(s.nodes.subspan(inst.firstNode), s.triangles.subspan(inst.firstTriangle), local, tmax,
                                  triangle)) {
                found = true;
                hit.triangle = triangle;
                hit.instance = inst.id;
                if (AnyHit) return true;
            }
        }
        return false;
    });
    hit.t = tfar;
    return found || stopped;
}

bool usable(glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) {
    // NaN compares false everywhere below, so such a ray would miss anyway; say it here once.
    return !std::isnan(origin.x + origin.y + origin.z + dir.x + dir.y + dir.z) && !std::isnan(tnear) &&
           !std::isnan(tfar) && tnear <= tfar;
}

} // namespace

bool occluded(const MeshView& mesh, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) {
    if (mesh.nodes.empty() || !usable(origin, dir, tnear, tfar)) return false;
    std::uint32_t triangle = 0;
    return traceMesh<true>(mesh.nodes, mesh.triangles, makeRay(origin, dir, tnear), tfar, triangle);
}

std::optional<BvhHit> intersect(const MeshView& mesh, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) {
    if (mesh.nodes.empty() || !usable(origin, dir, tnear, tfar)) return std::nullopt;
    BvhHit hit;
    if (!traceMesh<false>(mesh.nodes, mesh.triangles, makeRay(origin, dir, tnear), tfar, hit.triangle)) return std::nullopt;
    hit.t = tfar;
    return hit;
}

bool occluded(const SceneView& scene, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) {
    if (scene.topNodes.empty() || !usable(origin, dir, tnear, tfar)) return false;
    BvhHit hit;
    return traceScene<true>(scene, makeRay(origin, dir, tnear), tfar, hit);
}

std::optional<BvhHit> intersect(const SceneView& scene, glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) {
    if (scene.topNodes.empty() || !usable(origin, dir, tnear, tfar)) return std::nullopt;
    BvhHit hit;
    if (!traceScene<false>(scene, makeRay(origin, dir, tnear), tfar, hit)) return std::nullopt;
    return hit;
}

} // namespace rtgi::bvh
