// OM (and, for tests, PLY, OFF and STL) written through OpenMesh IO.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include "core/Error.h"
#include "model/detail/OpenMeshErrors.h"
#include "model/export/ModelExport.h"

namespace rtgi {
namespace {
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
using detail::CaptureOpenMeshErrors;
namespace fs = std::filesystem;
} // namespace

void writeOpenMesh(const C3DModel& m, ModelFormat format, bool binary, const fs::path& path) {
    TriMesh mesh;
    const bool keepAttributes = format != ModelFormat::Stl;
    if (keepAttributes) {
        mesh.request_vertex_normals();
        mesh.request_vertex_texcoords2D();
    }
    bool anyUv = false;
    for (const auto& v : m.vertices) if (v.uv != glm::vec2(0.0f)) { anyUv = true; break; }
    std::size_t triangles = 0;
    for (const auto& me : m.meshes) triangles += me.triangleCount();
    mesh.reserve(m.vertices.size(), triangles * 3, triangles);
    auto addVertex = [&](const Vertex& v) {
        auto h = mesh.add_vertex(TriMesh::Point(v.position.x, v.position.y, v.position.z));
        if (keepAttributes) {
            mesh.set_normal(h, TriMesh::Normal(v.normal.x, v.normal.y, v.normal.z));
            mesh.set_texcoord2D(h, TriMesh::TexCoord2D(v.uv.x, v.uv.y));
        }
        return h;
    };
    for (const auto& v : m.vertices) addVertex(v);
    {
        CaptureOpenMeshErrors quiet;  // "complex edge" complaints: handled below
        for (const auto& me : m.meshes)
            for (std::size_t t = 0; t + 2 < me.indices.size(); t += 3) {
                const std::uint32_t* i = &me.indices[t];
                TriMesh::FaceHandle f;
                if (i[0] != i[1] && i[1] != i[2] && i[0] != i[2])
                    f = mesh.add_face(mesh.vertex_handle(int(i[0])), mesh.vertex_handle(int(i[1])),
                                      mesh.vertex_handle(int(i[2])));
                if (!f.is_valid()) {
                    // Non-manifold or repeated corner: the halfedge structure refuses it, so
                    // the face goes on copies of its vertices and no triangle is lost.
                    auto a = addVertex(m.vertices[i[0]]), b = addVertex(m.vertices[i[1]]), c = addVertex(m.vertices[i[2]]);
                    mesh.add_face(a, b, c);
                }
            }
    }
    if (mesh.n_faces() != triangles)
        throw Error(path.string(), "OpenMesh kept " + std::to_string(mesh.n_faces()) + " of " +
                                       std::to_string(triangles) + " triangles");
    OpenMesh::IO::Options opt;
    if (binary || format == ModelFormat::Om) opt += OpenMesh::IO::Options::Binary;
    if (keepAttributes) {
        opt += OpenMesh::IO::Options::VertexNormal;
        if (anyUv) opt += OpenMesh::IO::Options::VertexTexCoord;
    } else {
        mesh.request_face_normals();
        mesh.update_face_normals();
        opt += OpenMesh::IO::Options::FaceNormal;
    }
    CaptureOpenMeshErrors capture;
    bool ok = false;
    try {
        ok = OpenMesh::IO::write_mesh(mesh, path.string(), opt);
    } catch (const std::exception& e) {
        throw Error(path.string(), std::string("OpenMesh: ") + e.what());
    }
    if (!ok) {
        std::string why = capture.said();
        throw Error(path.string(), "OpenMesh could not write the file" + (why.empty() ? std::string() : ": " + why));
    }
}

} // namespace rtgi
