#pragma once
// What every tree must satisfy, and random rays that compare a walk of the GPU layout with
// Embree (ReferenceScene), for the bvh tests.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "bvh/BvhLayout.h"
#include "bvh/BvhTraversal.h"
#include "reference/ReferenceScene.h"

namespace rtgi::bvh::test {

inline bool holds(glm::vec3 lo, glm::vec3 hi, glm::vec3 p) {
    return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
}

// What a leaf's item must satisfy: given its slot and the leaf's box, set `id` (what the
// slot stores, to be counted once) and return what is wrong, or "".
using LeafItemCheck = std::function<std::string(std::uint32_t slot, glm::vec3 lo, glm::vec3 hi, std::uint32_t& id)>;

// Every slot in exactly one leaf and every id stored once, children after parents and
// reached once, every box holding its child node's boxes (and, by `check`, its leaf's
// items), no deeper than the walk's stack. Returns the first thing wrong, or "".
inline std::string shapeProblem(std::span<const BvhNode> nodes, std::size_t slots, std::size_t ids, const LeafItemCheck& check) {
    if (nodes.empty()) return "no root node";
    std::vector<int> slotUses(slots, 0), idUses(ids, 0), nodeUses(nodes.size(), 0);
    struct Item {
        std::uint32_t node, depth;
    };
    std::vector<Item> todo{{0, 1}};
    nodeUses[0] = 1;
    while (!todo.empty()) {
        const Item it = todo.back();
        todo.pop_back();
        if (it.depth > kMaxDepth) return "node " + std::to_string(it.node) + " deeper than the stack";
        const BvhNode& n = nodes[it.node];
        const glm::vec3 mins[2] = {n.leftMin, n.rightMin}, maxs[2] = {n.leftMax, n.rightMax};
        const std::uint32_t links[2] = {n.leftLink, n.rightLink}, counts[2] = {n.leftCount, n.rightCount};
        for (int k = 0; k < 2; ++k) {
            const std::string where = "node " + std::to_string(it.node) + (k ? " right" : " left");
            if (isLeaf(links[k])) {
                const std::uint32_t first = leafFirst(links[k]);
                if (std::uint64_t(first) + counts[k] > slots) return where + ": leaf past the last slot";
                for (std::uint32_t i = first; i < first + counts[k]; ++i) {
                    ++slotUses[i];
                    std::uint32_t id = 0;
                    if (std::string p = check(i, mins[k], maxs[k], id); !p.empty()) return where + ": " + p;
                    if (id >= ids) return where + ": id " + std::to_string(id) + " out of range";
                    ++idUses[id];
                }
            } else {
                const std::uint32_t c = links[k];
                if (counts[k] != 0) return where + ": inner child with a count";
                if (c <= it.node || c >= nodes.size()) return where + ": child index " + std::to_string(c) + " not after its parent";
                if (nodeUses[c]++) return where + ": node " + std::to_string(c) + " reached twice";
                const BvhNode& cn = nodes[c];
                for (glm::vec3 v : {cn.leftMin, cn.leftMax, cn.rightMin, cn.rightMax})
                    if (!holds(mins[k], maxs[k], v)) return where + ": box does not hold its child's boxes";
                todo.push_back({c, it.depth + 1});
            }
        }
    }
    for (std::size_t i = 0; i < slotUses.size(); ++i)
        if (slotUses[i] != 1) return "slot " + std::to_string(i) + " in " + std::to_string(slotUses[i]) + " leaves";
    for (std::size_t i = 0; i < idUses.size(); ++i)
        if (idUses[i] != 1) return "id " + std::to_string(i) + " stored " + std::to_string(idUses[i]) + " times";
    for (std::size_t i = 0; i < nodeUses.size(); ++i)
        if (nodeUses[i] != 1) return "node " + std::to_string(i) + " unreachable";
    return "";
}

// A mesh's tree: every triangle in exactly one leaf, inside that leaf's box.
inline std::string treeProblem(const MeshView& m, std::size_t triangleCount) {
    if (m.triangles.size() != triangleCount)
        return std::to_string(m.triangles.size()) + " triangles stored of " + std::to_string(triangleCount);
    return shapeProblem(m.nodes, m.triangles.size(), triangleCount,
                        [&](std::uint32_t slot, glm::vec3 lo, glm::vec3 hi, std::uint32_t& id) -> std::string {
                            const BvhTriangle& t = m.triangles[slot];
                            id = t.id;
                            for (glm::vec3 v : {t.v0, t.v1, t.v2})
                                if (!holds(lo, hi, v)) return "box misses a vertex of triangle " + std::to_string(t.id);
                            return "";
                        });
}

inline std::span<const float> floats(const std::vector<glm::vec3>& p) { return {&p[0].x, 3 * p.size()}; }

struct Ray {
    glm::vec3 origin, dir;
    float tnear, tfar;
};

// Origins in the box [lo, hi], directions uniform on the sphere and not unit length (a
// random scale in [0.5, 2]: t is in units of |dir|), half the rays unbounded and half of
// a random length up to a fifth of the box's diagonal, so occluded() sees hits and misses.
inline std::vector<Ray> randomRays(glm::vec3 lo, glm::vec3 hi, std::size_t count, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const float diagonal = glm::length(hi - lo);
    std::vector<Ray> rays(count);
    for (std::size_t i = 0; i < count; ++i) {
        const glm::vec3 o = lo + (hi - lo) * glm::vec3(u(rng), u(rng), u(rng));
        const float z = 2.0f * u(rng) - 1.0f, phi = 6.2831853f * u(rng), s = std::sqrt(std::max(0.0f, 1.0f - z * z));
        const glm::vec3 d = glm::vec3(s * std::cos(phi), s * std::sin(phi), z) * (0.5f + 1.5f * u(rng));
        const float tfar = (i % 2) ? INFINITY : u(rng) * 0.2f * diagonal / glm::length(d);
        rays[i] = {o, d, 0.0f, tfar};
    }
    return rays;
}

// Counts of what a comparison with Embree found.
struct Agreement {
    std::size_t rays = 0, hits = 0, occludedDiffer = 0, hitMissDiffer = 0, tDiffer = 0, idTies = 0;
};

// occluded() and intersect() of a view against Embree on every ray. t agrees within a
// relative 1e-4 (two intersection formulas round differently); a different triangle at the
// same t is a tie at a shared edge or vertex, counted apart when the triangle we name
// really lies at that t on the ray (`tieAt(hit, ray)` gives its t, or nothing).
// `idOf` maps our hit to Embree's triangle numbering (two levels: the instance's first
// triangle in the flattened world mesh plus the triangle); none: the triangle id as is.
template <class View>
Agreement compare(const View& view, const reference::ReferenceScene& embree, const std::vector<Ray>& rays,
                  const std::function<std::optional<float>(const BvhHit&, const Ray&)>& tieAt = {},
                  const std::function<std::uint32_t(const BvhHit&)>& idOf = {}) {
    Agreement a;
    for (const Ray& r : rays) {
        ++a.rays;
        const bool ours = occluded(view, r.origin, r.dir, r.tnear, r.tfar);
        const bool theirs = embree.occluded(r.origin, r.dir, r.tnear, r.tfar);
        a.occludedDiffer += ours != theirs;
        const auto h = intersect(view, r.origin, r.dir, r.tnear, r.tfar);
        const auto e = embree.intersect(r.origin, r.dir, r.tnear, r.tfar);
        if (bool(h) != bool(e)) {
            ++a.hitMissDiffer;
            continue;
        }
        if (!h) continue;
        ++a.hits;
        if (!(std::abs(h->t - e->t) <= 1e-4f * std::max(1.0f, e->t))) {
            ++a.tDiffer;
            continue;
        }
        if ((idOf ? idOf(*h) : h->triangle) != e->triangle) {
            const std::optional<float> t = tieAt ? tieAt(*h, r) : std::nullopt;
            if (t && std::abs(*t - e->t) <= 1e-4f * std::max(1.0f, e->t))
                ++a.idTies;
            else
                ++a.tDiffer;
        }
    }
    return a;
}

inline std::ostream& operator<<(std::ostream& os, const Agreement& a) {
    return os << a.rays << " rays, " << a.hits << " hits; occluded() differs on " << a.occludedDiffer
              << ", hit/miss on " << a.hitMissDiffer << ", t or triangle on " << a.tDiffer << ", edge ties " << a.idTies;
}

} // namespace rtgi::bvh::test
