#include "model/export/Processing.h"

#include <cmath>
#include <cstring>
#include <unordered_map>

#include "core/Error.h"
#include "model/CMd2Model.h"
#include "model/MeshProcessing.h"
#include "model/Normals.h"

namespace rtgi {

Axis conventionalUp(std::optional<ModelFormat> format) {
    return format && formatInfo(*format).zUp ? Axis::Z : Axis::Y;
}

void scaleModel(C3DModel& m, float s) {
    if (!(s > 0.0f) || !std::isfinite(s)) throw Error("scale must be a positive finite number");
    for (auto& v : m.vertices) v.position *= s;
    for (auto& c : m.cameras) { c.position *= s; c.target *= s; }
    for (auto& l : m.lights) l.position *= s;
    if (m.keyframes)
        for (auto& f : m.keyframes->frames) { f.scale *= s; f.translate *= s; }
}

void changeUpAxis(C3DModel& m, Axis from, Axis to) {
    if (from == to) return;
    if (m.keyframes && m.keyframes->frames.size() > 1)
        throw Error(m.sourceName, "cannot rotate packed keyframes; decode a frame first");
    const bool yToZ = from == Axis::Y;
    auto rot = [yToZ](glm::vec3 p) { return yToZ ? glm::vec3(p.x, -p.z, p.y) : glm::vec3(p.x, p.z, -p.y); };
    for (auto& v : m.vertices) { v.position = rot(v.position); v.normal = rot(v.normal); }
    for (auto& c : m.cameras) { c.position = rot(c.position); c.target = rot(c.target); }
    for (auto& l : m.lights) l.position = rot(l.position);
    m.keyframes.reset();  // one frame at most, already decoded into the vertices
}

void recomputeNormals(C3DModel& m) {
    // Weld by position value so faces across texture seams smooth together.
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> posOf(m.vertices.size());
    struct Key {
        glm::vec3 p;
        bool operator==(const Key& o) const { return p == o.p; }
    };
    struct Hash {
        std::size_t operator()(const Key& k) const {
            std::uint32_t u[3];
            std::memcpy(u, &k.p, 12);
            return (std::size_t(u[0]) * 73856093u) ^ (std::size_t(u[1]) * 19349663u) ^ (std::size_t(u[2]) * 83492791u);
        }
    };
    std::unordered_map<Key, std::uint32_t, Hash> index;
    index.reserve(m.vertices.size());
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
        glm::vec3 p = m.vertices[i].position;
        if (p.x == 0.0f) p.x = 0.0f;  // -0 and +0 are one position
        if (p.y == 0.0f) p.y = 0.0f;
        if (p.z == 0.0f) p.z = 0.0f;
        auto [it, added] = index.try_emplace(Key{p}, std::uint32_t(positions.size()));
        if (added) positions.push_back(p);
        posOf[i] = it->second;
    }
    std::vector<std::uint32_t> tris;
    for (const auto& mesh : m.meshes)
        for (auto i : mesh.indices) tris.push_back(posOf[i]);
    std::vector<std::uint32_t> groups(tris.size() / 3, 1u);
    std::vector<glm::vec3> corner;
    computeCornerNormals(positions, tris, groups, SmoothingMode::GroupId, corner);
    std::size_t c = 0;
    for (const auto& mesh : m.meshes)
        for (auto i : mesh.indices) m.vertices[i].normal = corner[c++];
}

std::size_t weldVerticesWithin(C3DModel& m, float eps) {
    if (!(eps >= 0.0f) || !std::isfinite(eps)) throw Error("weld tolerance must be a finite number >= 0");
    if (eps > 0.0f) {
        // Grid of cell size eps on position: a match is in the vertex's cell or a neighbour.
        struct CellHash {
            std::size_t operator()(const glm::i64vec3& c) const {
                return std::size_t(c.x * 73856093ll) ^ std::size_t(c.y * 19349663ll) ^ std::size_t(c.z * 83492791ll);
            }
        };
        std::unordered_map<glm::i64vec3, std::vector<std::uint32_t>, CellHash> grid;
        grid.reserve(m.vertices.size());
        auto near = [eps](const Vertex& a, const Vertex& b) {
            auto le = [eps](float x) { return std::fabs(x) <= eps; };
            glm::vec3 dp = a.position - b.position, dn = a.normal - b.normal;
            glm::vec2 dt = a.uv - b.uv;
            return le(dp.x) && le(dp.y) && le(dp.z) && le(dn.x) && le(dn.y) && le(dn.z) && le(dt.x) && le(dt.y);
        };
        auto cellOf = [eps](const glm::vec3& p) {
            return glm::i64vec3(std::int64_t(std::floor(double(p.x) / eps)), std::int64_t(std::floor(double(p.y) / eps)),
                                std::int64_t(std::floor(double(p.z) / eps)));
        };
        for (std::size_t i = 0; i < m.vertices.size(); ++i) {
            Vertex& v = m.vertices[i];
            const glm::i64vec3 c = cellOf(v.position);
            bool snapped = false;
            for (int dx = -1; dx <= 1 && !snapped; ++dx)
                for (int dy = -1; dy <= 1 && !snapped; ++dy)
                    for (int dz = -1; dz <= 1 && !snapped; ++dz) {
                        auto it = grid.find(c + glm::i64vec3(dx, dy, dz));
                        if (it == grid.end()) continue;
                        for (auto r : it->second)
                            if (near(v, m.vertices[r])) { v = m.vertices[r]; snapped = true; break; }
                    }
            if (!snapped) grid[c].push_back(std::uint32_t(i));
        }
    }
    return weldVertices(m);
}

std::size_t mergeMeshesByMaterial(C3DModel& m) {
    std::vector<Mesh> out;
    std::unordered_map<int, std::size_t> slot;
    for (auto& mesh : m.meshes) {
        auto [it, added] = slot.try_emplace(mesh.material, out.size());
        if (added) out.push_back(std::move(mesh));
        else {
            auto& dst = out[it->second].indices;
            dst.insert(dst.end(), mesh.indices.begin(), mesh.indices.end());
        }
    }
    const std::size_t removed = m.meshes.size() - out.size();
    m.meshes = std::move(out);
    return removed;
}

C3DModel md2Frame(const C3DModel& m, std::size_t frame) {
    if (!m.keyframes) {
        if (frame == 0) return m;
        throw Error(m.sourceName, "frame " + std::to_string(frame) + " requested, but the model has no keyframes");
    }
    const std::size_t n = m.keyframes->frames.size();
    if (frame >= n)
        throw Error(m.sourceName, "frame " + std::to_string(frame) + " out of range (the model has " +
                                      std::to_string(n) + " frames: 0.." + std::to_string(n - 1) + ")");
    C3DModel out;
    out.format = m.format;
    out.sourceName = m.sourceName;
    out.vertices = m.vertices;
    out.meshes = m.meshes;
    out.materials = m.materials;
    out.textures = m.textures;
    out.cameras = m.cameras;
    out.lights = m.lights;
    std::vector<glm::vec3> p, nrm;
    interpolateMd2(*m.keyframes, frame, frame, 0.0f, p, nrm);
    for (std::size_t i = 0; i < out.vertices.size(); ++i) {
        out.vertices[i].position = p[i];
        out.vertices[i].normal = nrm[i];
    }
    return out;
}

} // namespace rtgi
