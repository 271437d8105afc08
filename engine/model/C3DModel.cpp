#include "model/C3DModel.h"

#include <cmath>
#include <cstdio>

#include "core/Error.h"

namespace rtgi {

const char* toString(TextureRole role) {
    switch (role) {
    case TextureRole::Diffuse: return "diffuse";
    case TextureRole::Ambient: return "ambient";
    case TextureRole::Specular: return "specular";
    case TextureRole::Bump: return "bump";
    case TextureRole::Opacity: return "opacity";
    case TextureRole::Count: break;
    }
    return "?";
}

std::size_t C3DModel::triangleCount() const {
    std::size_t n = 0;
    for (const auto& m : meshes) n += m.triangleCount();
    return n;
}

Bounds C3DModel::bounds() const {
    // Only referenced vertices count: a file may carry unused points far away.
    Bounds b;
    std::vector<bool> used(vertices.size(), false);
    for (const auto& m : meshes)
        for (auto i : m.indices)
            if (i < vertices.size() && !used[i]) {
                used[i] = true;
                b.add(vertices[i].position);
            }
    return b;
}

std::string C3DModel::summary() const {
    Bounds b = bounds();
    if (b.empty()) b.min = b.max = glm::vec3(0.0f);
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s: %zu meshes, %zu triangles, %zu vertices, %zu materials, %zu textures, "
                  "%zu frames, %zu animations, bounds [%.4f %.4f %.4f]..[%.4f %.4f %.4f]",
                  format ? toString(*format) : "", meshes.size(), triangleCount(), vertices.size(),
                  materials.size(), textures.size(), frameCount(), animations.size(),
                  double(b.min.x), double(b.min.y), double(b.min.z), double(b.max.x),
                  double(b.max.y), double(b.max.z));
    return buf;
}

RenderArrays C3DModel::renderArrays() const {
    RenderArrays a;
    a.vertices = vertices;
    a.indices.reserve(triangleCount() * 3);
    for (const auto& m : meshes) {
        DrawRange r;
        r.firstIndex = static_cast<std::uint32_t>(a.indices.size());
        r.indexCount = static_cast<std::uint32_t>(m.indices.size());
        r.material = m.material;
        a.indices.insert(a.indices.end(), m.indices.begin(), m.indices.end());
        a.ranges.push_back(r);
    }
    return a;
}

void C3DModel::validate() const {
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        const auto& v = vertices[i];
        for (int k = 0; k < 3; ++k)
            if (!std::isfinite(v.position[k]) || !std::isfinite(v.normal[k]))
                throw Error(sourceName, "vertex " + std::to_string(i) + " is not finite");
    }
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const auto& mesh = meshes[m];
        if (mesh.indices.size() % 3)
            throw Error(sourceName, "mesh " + std::to_string(m) + " index count not a multiple of 3");
        if (mesh.material < -1 || mesh.material >= int(materials.size()))
            throw Error(sourceName, "mesh " + std::to_string(m) + " material out of range");
        for (auto i : mesh.indices)
            if (i >= vertices.size())
                throw Error(sourceName, "mesh " + std::to_string(m) + " index out of range");
    }
    for (const auto& mat : materials)
        for (int t : mat.textures)
            if (t < -1 || t >= int(textures.size()))
                throw Error(sourceName, "material " + mat.name + " texture out of range");
    if (keyframes) {
        if (keyframes->sourceVertex.size() != vertices.size())
            throw Error(sourceName, "keyframe vertex map size mismatch");
        for (auto s : keyframes->sourceVertex)
            if (s >= keyframes->sourceVertexCount) throw Error(sourceName, "keyframe source vertex out of range");
        for (const auto& f : keyframes->frames)
            if (f.packed.size() != 4u * keyframes->sourceVertexCount)
                throw Error(sourceName, "frame " + f.name + " has the wrong size");
    }
}

} // namespace rtgi
