#include "model/MeshProcessing.h"

#include <cstring>

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "model/detail/FlatHash.h"

namespace rtgi {

namespace {

std::uint32_t bits(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
}

// Exact-position key, so welding never moves geometry.
detail::Key96 positionKey(const glm::vec3& p) { return {bits(p.x), bits(p.y), bits(p.z)}; }

bool sameVertex(const Vertex& a, const Vertex& b) { return std::memcmp(&a, &b, sizeof(Vertex)) == 0; }

} // namespace

std::size_t weldVertices(C3DModel& model) {
    if (model.keyframes) return 0;  // MD2 vertices map to frame data one to one
    detail::FlatHash96 map(model.vertices.size());
    std::vector<std::uint32_t> remap(model.vertices.size());
    std::vector<Vertex> out;
    out.reserve(model.vertices.size());
    for (std::size_t i = 0; i < model.vertices.size(); ++i) {
        const Vertex& v = model.vertices[i];
        // Hash on position, normal x and uv; confirm on the whole vertex.
        detail::Key96 k{bits(v.position.x) ^ bits(v.uv.x) * 31u, bits(v.position.y) ^ bits(v.normal.x) * 17u,
                        bits(v.position.z) ^ bits(v.uv.y) * 13u ^ bits(v.normal.z)};
        std::uint32_t id = std::uint32_t(out.size());
        std::uint32_t got = map.findOrInsert(k, id);
        if (got != id && !sameVertex(out[got], v)) got = id;
        if (got == id) out.push_back(v);
        remap[i] = got;
    }
    std::size_t removed = model.vertices.size() - out.size();
    for (auto& m : model.meshes)
        for (auto& i : m.indices) i = remap[i];
    model.vertices = std::move(out);
    return removed;
}

std::size_t dropDegenerateTriangles(C3DModel& model) {
    std::size_t removed = 0;
    for (auto& m : model.meshes) {
        std::size_t w = 0;
        for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
            std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
            const glm::vec3 &pa = model.vertices[a].position, &pb = model.vertices[b].position,
                            &pc = model.vertices[c].position;
            bool degenerate = a == b || b == c || a == c || glm::length(glm::cross(pb - pa, pc - pa)) == 0.0f;
            if (degenerate) { ++removed; continue; }
            m.indices[w++] = a;
            m.indices[w++] = b;
            m.indices[w++] = c;
        }
        m.indices.resize(w);
    }
    return removed;
}

TopologyReport analyseTopology(const Mesh& mesh, const std::vector<Vertex>& vertices) {
    using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
    TriMesh om;
    TopologyReport rep;
    detail::FlatHash96 map(vertices.size());
    std::vector<TriMesh::VertexHandle> handle;
    std::vector<std::uint32_t> welded(vertices.size(), 0xFFFFFFFFu);
    auto vertexFor = [&](std::uint32_t i) {
        if (welded[i] == 0xFFFFFFFFu) {
            std::uint32_t id = std::uint32_t(handle.size());
            std::uint32_t got = map.findOrInsert(positionKey(vertices[i].position), id);
            if (got == id) {
                const glm::vec3& p = vertices[i].position;
                handle.push_back(om.add_vertex(TriMesh::Point(p.x, p.y, p.z)));
            }
            welded[i] = got;
        }
        return handle[welded[i]];
    };
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        TriMesh::VertexHandle v[3] = {vertexFor(mesh.indices[t]), vertexFor(mesh.indices[t + 1]),
                                      vertexFor(mesh.indices[t + 2])};
        TriMesh::FaceHandle f;
        if (v[0] != v[1] && v[1] != v[2] && v[0] != v[2]) f = om.add_face(v[0], v[1], v[2]);
        if (!f.is_valid()) {
            // Non-manifold or degenerate: give the face its own vertices.
            TriMesh::VertexHandle c[3];
            // Copy the point first: om.point() is a reference into the point array that
            // add_vertex may reallocate (heap-use-after-free found by ASan).
            for (int k = 0; k < 3; ++k) {
                const TriMesh::Point p = om.point(v[k]);
                c[k] = om.add_vertex(p);
            }
            f = om.add_face(c[0], c[1], c[2]);
            ++rep.duplicatedFaces;
        }
    }
    rep.vertices = om.n_vertices();
    rep.faces = om.n_faces();
    for (auto e : om.edges())
        if (om.is_boundary(e)) ++rep.boundaryEdges;
    // Components by flood fill over faces.
    std::vector<char> seen(om.n_faces(), 0);
    std::vector<TriMesh::FaceHandle> stack;
    for (auto f : om.faces()) {
        if (seen[std::size_t(f.idx())]) continue;
        ++rep.components;
        stack.push_back(f);
        seen[std::size_t(f.idx())] = 1;
        while (!stack.empty()) {
            auto g = stack.back();
            stack.pop_back();
            for (auto h : om.ff_range(g))
                if (!seen[std::size_t(h.idx())]) { seen[std::size_t(h.idx())] = 1; stack.push_back(h); }
        }
    }
    return rep;
}

} // namespace rtgi
