#pragma once
// Triangulating one planar-ish polygon (an OBJ face with more than three corners).
//
//     std::vector<std::uint32_t> tris;          // corner numbers, 3 per triangle
//     rtgi::triangulatePolygon(points, tris);   // always points.size() - 2 triangles
//
// Ear clipping in the polygon's best-fit plane (Newell's normal), so concave faces come
// out right. It always emits n - 2 triangles: when no ear is found (self-intersecting or
// degenerate input) it clips the flattest remaining corner anyway, because a loader must
// never drop a triangle the file asked for. Above limits::kEarClipMaxCorners corners
// (LoadLimits.h) it fans from the first corner, in linear time.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace rtgi {

void triangulatePolygon(std::span<const glm::vec3> points, std::vector<std::uint32_t>& out);

} // namespace rtgi
