#pragma once
// The 162 vertex normals MD2 files index (Quake II's table): the vertices of an
// icosahedron subdivided to frequency 4, projected onto the unit sphere, in the order the
// format defines. An MD2 vertex stores one byte, an index into this table.
//
//     glm::vec3 n = rtgi::md2Normal(vertexByte3);   // index < kMd2NormalCount
#include <array>

#include <glm/glm.hpp>

namespace rtgi {

constexpr int kMd2NormalCount = 162;
const std::array<glm::vec3, kMd2NormalCount>& md2Normals();
inline const glm::vec3& md2Normal(int index) { return md2Normals()[static_cast<std::size_t>(index)]; }

} // namespace rtgi
