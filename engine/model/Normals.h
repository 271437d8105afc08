#pragma once
// Vertex normals for faces that have none, honouring smoothing groups.
//
//     std::vector<glm::vec3> n;   // one per triangle corner
//     rtgi::computeCornerNormals(positions, triangles, groups, rtgi::SmoothingMode::Bitmask, n);
//
// Each corner's normal is the angle-weighted sum of the unit normals of the faces around
// its position that share its smoothing group. Angle weighting (Thürmer and Wüthrich)
// makes the result independent of how a flat region is tessellated, which area weighting
// is not. A face in group 0 is flat. Degenerate faces (zero area) contribute nothing and
// take the normal of their smoothed neighbours, or +Z when they have none.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace rtgi {

enum class SmoothingMode {
    Bitmask,  // 3DS: two faces smooth together when their 32-bit masks share a bit
    GroupId,  // OBJ `s N`: two faces smooth together when they have the same non-zero N
};

// triangles: 3 position indices per face (all < positions.size(), checked by the caller);
// groups: one per face. out receives 3 unit normals per face.
void computeCornerNormals(std::span<const glm::vec3> positions,
                          std::span<const std::uint32_t> triangles,
                          std::span<const std::uint32_t> groups, SmoothingMode mode,
                          std::vector<glm::vec3>& out);

// The unit normal of a triangle, or zero when it has no area.
glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

} // namespace rtgi
