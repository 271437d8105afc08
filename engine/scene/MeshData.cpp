#include "scene/MeshData.h"

#include <cmath>

namespace rtgi {
namespace {
constexpr float kPi = 3.14159265358979f;
}

void MeshData::append(const MeshData& other, const glm::mat4& transform) {
    const auto base = std::uint32_t(vertices.size());
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(transform)));
    // A mirroring transform flips winding; keep faces counter-clockwise.
    const bool mirrored = glm::determinant(glm::mat3(transform)) < 0.0f;
    for (const Vertex& v : other.vertices) {
        glm::vec3 n = normalMatrix * v.normal;
        float len = glm::length(n);
        vertices.push_back({glm::vec3(transform * glm::vec4(v.position, 1.0f)), len > 0 ? n / len : v.normal, v.uv});
    }
    for (std::size_t i = 0; i + 2 < other.indices.size(); i += 3) {
        indices.push_back(base + other.indices[i]);
        indices.push_back(base + other.indices[i + (mirrored ? 2 : 1)]);
        indices.push_back(base + other.indices[i + (mirrored ? 1 : 2)]);
    }
}

MeshData makeBox(const glm::vec3& size) {
    MeshData m;
    const glm::vec3 h = size * 0.5f;
    // Each face: normal, and two axes spanning it (u x v = normal, so winding is CCW).
    const glm::vec3 faces[6][3] = {
        {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
        {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
    };
    for (const auto& f : faces) {
        const auto base = std::uint32_t(m.vertices.size());
        const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
        for (const auto& c : corners) {
            glm::vec3 p = f[0] + f[1] * c.x + f[2] * c.y;
            m.vertices.push_back({p * h, f[0], (c + 1.0f) * 0.5f});
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) m.indices.push_back(base + i);
    }
    return m;
}

MeshData makePlane(float sizeX, float sizeZ, int tiles) {
    MeshData m;
    tiles = std::max(1, tiles);
    for (int z = 0; z <= tiles; ++z)
        for (int x = 0; x <= tiles; ++x) {
            float u = float(x) / float(tiles), v = float(z) / float(tiles);
            m.vertices.push_back({{(u - 0.5f) * sizeX, 0, (v - 0.5f) * sizeZ}, {0, 1, 0}, {u * float(tiles), v * float(tiles)}});
        }
    const auto row = std::uint32_t(tiles + 1);
    for (std::uint32_t z = 0; z < std::uint32_t(tiles); ++z)
        for (std::uint32_t x = 0; x < std::uint32_t(tiles); ++x) {
            std::uint32_t a = z * row + x, b = a + 1, c = a + row, d = c + 1;
            for (std::uint32_t i : {a, c, b, b, c, d}) m.indices.push_back(i);
        }
    return m;
}

MeshData makeSphere(float radius, int segments, int rings) {
    MeshData m;
    segments = std::max(3, segments);
    rings = std::max(2, rings);
    for (int r = 0; r <= rings; ++r) {
        float theta = kPi * float(r) / float(rings);
        for (int s = 0; s <= segments; ++s) {
            float phi = 2.0f * kPi * float(s) / float(segments);
            glm::vec3 n{std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi)};
            m.vertices.push_back({n * radius, n, {float(s) / float(segments), float(r) / float(rings)}});
        }
    }
    const auto row = std::uint32_t(segments + 1);
    for (std::uint32_t r = 0; r < std::uint32_t(rings); ++r)
        for (std::uint32_t s = 0; s < std::uint32_t(segments); ++s) {
            std::uint32_t a = r * row + s, b = a + 1, c = a + row, d = c + 1;
            if (r != 0) for (std::uint32_t i : {a, c, b}) m.indices.push_back(i);
            if (r + 1 != std::uint32_t(rings)) for (std::uint32_t i : {b, c, d}) m.indices.push_back(i);
        }
    return m;
}

MeshData makeCylinder(float radius, float height, int segments) {
    MeshData m;
    segments = std::max(3, segments);
    for (int s = 0; s <= segments; ++s) {
        float phi = 2.0f * kPi * float(s) / float(segments);
        glm::vec3 n{std::cos(phi), 0, -std::sin(phi)};
        float u = float(s) / float(segments);
        m.vertices.push_back({n * radius, n, {u, 0}});
        m.vertices.push_back({n * radius + glm::vec3(0, height, 0), n, {u, 1}});
    }
    for (std::uint32_t s = 0; s < std::uint32_t(segments); ++s) {
        std::uint32_t a = 2 * s, b = a + 1, c = a + 2, d = a + 3;
        for (std::uint32_t i : {a, c, b, b, c, d}) m.indices.push_back(i);
    }
    for (int cap = 0; cap < 2; ++cap) {
        const float y = cap ? height : 0.0f;
        const glm::vec3 n{0, cap ? 1.0f : -1.0f, 0};
        const auto centre = std::uint32_t(m.vertices.size());
        m.vertices.push_back({{0, y, 0}, n, {0.5f, 0.5f}});
        for (int s = 0; s <= segments; ++s) {
            float phi = 2.0f * kPi * float(s) / float(segments);
            m.vertices.push_back({{std::cos(phi) * radius, y, -std::sin(phi) * radius}, n,
                                  {0.5f + 0.5f * std::cos(phi), 0.5f + 0.5f * std::sin(phi)}});
        }
        for (std::uint32_t s = 0; s < std::uint32_t(segments); ++s) {
            std::uint32_t a = centre + 1 + s, b = a + 1;
            if (cap) for (std::uint32_t i : {centre, a, b}) m.indices.push_back(i);
            else for (std::uint32_t i : {centre, b, a}) m.indices.push_back(i);
        }
    }
    return m;
}

} // namespace rtgi
