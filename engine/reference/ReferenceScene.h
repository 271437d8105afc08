#pragma once
// The triangles a reference AO image is ray traced against, held in an Embree BVH.
//
// Build it once per scene and reuse it for every view; it is immutable and safe to query
// from many threads. Positions are xyz triples in the same space as the G-buffer samples
// you will pass (eye space is fine: transform the model's vertices by the view matrix
// first). Triangles are double-sided for occlusion: a back face blocks a ray as well.
//
//     std::vector<float> xyz = ...;            // 3 floats a vertex
//     std::vector<std::uint32_t> tri = ...;    // 3 indices a triangle
//     rtgi::reference::ReferenceScene scene(xyz, tri);
//
// Throws rtgi::Error on malformed input (size not a multiple of 3, an index out of range,
// a non-finite coordinate) or when Embree fails. Degenerate triangles are allowed (they
// never occlude).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>

#include <glm/glm.hpp>

#include "reference/Hash.h"

namespace rtgi::reference {

class ReferenceScene {
public:
    ReferenceScene(std::span<const float> positions, std::span<const std::uint32_t> indices);
    ~ReferenceScene();
    ReferenceScene(ReferenceScene&&) noexcept;
    ReferenceScene& operator=(ReferenceScene&&) noexcept;
    ReferenceScene(const ReferenceScene&) = delete;
    ReferenceScene& operator=(const ReferenceScene&) = delete;

    std::size_t triangleCount() const;
    std::size_t vertexCount() const;
    glm::vec3 boundsMin() const; // of the referenced vertices; all zero when empty
    glm::vec3 boundsMax() const;
    // Hash of the vertex and index arrays as given: part of the reference cache key.
    Hash128 geometryHash() const;

    // Whether the segment origin + t*dir, t in [tnear, tfar], hits any triangle. dir need
    // not be unit length; t is in units of |dir|. For tests and one-off queries; the
    // integrator uses packets.
    bool occluded(glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) const;

    // The nearest hit of origin + t*dir, t in [tnear, tfar] (t in units of |dir|), or
    // nullopt. `normal` is the hit triangle's geometric normal, unit length, in the
    // triangle's winding (right-handed: (v1-v0) x (v2-v0)); flip it against dir for the
    // side the ray came from. `triangle` indexes the triangles in the order given. A
    // degenerate triangle is never hit. Used to get exact geometric normals of the
    // pixels a camera sees (tools/tradeoff) and by tests.
    struct Hit {
        float t = 0.0f;
        std::uint32_t triangle = 0;
        glm::vec3 normal{0.0f};
    };
    std::optional<Hit> intersect(glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) const;

    struct Impl; // Embree handles; defined in EmbreeScene.h (private to the library)
    const Impl& impl() const { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

} // namespace rtgi::reference
