#pragma once
// A mesh on the GPU: one vertex buffer, one index buffer, and submeshes that each draw a
// range with one material (and its diffuse texture, if any).
//
//     auto box = CMesh::create(device, makeBox({1, 1, 1}), "box");
//     auto sponza = CMesh::create(device, loadModel("sponza.obj"), "sponza");  // + textures
//
// Textures are decoded once (OpenImageIO), uploaded with mipmaps, and shared by every
// submesh that names the same file. An untextured material binds no texture: nothing is
// allocated for what a scene does not use.
//
// The GPU copy is welded and reordered for the rasterizer (model/MeshOptimization.h): the
// same triangles per submesh, fewer vertices, better vertex-cache order. Pass
// {.optimize = false} to upload the arrays in the order they came (benchmarks compare both).
// Every submesh knows its model-space box, and the boxes of its chunks: consecutive runs
// of at most kChunkTriangles triangles in index order (the order the loader and any
// optimiser left, never changed here). A scene manager culling against a frustum skips
// a submesh whose box is outside and, inside one that crosses the frustum's edge, the
// chunks outside (CBasicSceneManager::draw with DrawOptions::frustum).
#include <memory>
#include <string>
#include <vector>

#include "model/C3DModel.h"
#include "render/CRenderDevice.h"
#include "scene/MeshData.h"

namespace rtgi {

// The vertex layout of rtgi::Vertex (position, normal, uv at locations 0, 1, 2).
render::VertexLayout staticMeshLayout();

struct MeshUploadOptions {
    bool optimize = true;   // weld, vertex-cache and vertex-fetch order (MeshOptimization.h)
};

class CMesh {
public:
    // Triangles a chunk holds at most. Small enough that a chunk of Sponza covers a piece
    // of one arch or pillar, large enough that a frame tests a few hundred boxes.
    static constexpr std::uint32_t kChunkTriangles = 256;
    struct Chunk {
        std::uint32_t firstIndex = 0, indexCount = 0;
        Bounds bounds;   // of the vertices its triangles use
    };
    struct Submesh {
        std::uint32_t firstIndex = 0, indexCount = 0;
        Material material;
        render::ShaderResourceViewHandle diffuse;   // invalid: untextured
        Bounds bounds;                              // of the vertices its range uses
        std::vector<Chunk> chunks;                  // the range in order, kChunkTriangles each
    };

    static std::shared_ptr<CMesh> create(render::CRenderDevice& device, const MeshData& data, std::string label,
                                         const MeshUploadOptions& options = {});
    static std::shared_ptr<CMesh> create(render::CRenderDevice& device, const C3DModel& model, std::string label,
                                         const MeshUploadOptions& options = {});
    ~CMesh();
    CMesh(const CMesh&) = delete;
    CMesh& operator=(const CMesh&) = delete;

    render::BufferHandle vertexBuffer() const { return vertices_; }
    render::BufferHandle indexBuffer() const { return indices_; }
    const std::vector<Submesh>& submeshes() const { return submeshes_; }
    std::size_t triangleCount() const { return triangles_; }
    const Bounds& bounds() const { return bounds_; }
    const std::string& label() const { return label_; }

    // CPU copies of what was uploaded, kept for tools that need the geometry again
    // (ray-traced reference AO): the optimised order when options.optimize was set.
    const std::vector<Vertex>& cpuVertices() const { return cpuVertices_; }
    const std::vector<std::uint32_t>& cpuIndices() const { return cpuIndices_; }

private:
    explicit CMesh(render::CRenderDevice& device) : device_(device) {}
    void upload(RenderArrays& arrays, const MeshUploadOptions& options);
    // Fills every submesh's bounds and chunks from the CPU copies (the uploaded order).
    void boundSubmeshes();

    render::CRenderDevice& device_;
    std::string label_;
    render::BufferHandle vertices_, indices_;
    std::vector<Submesh> submeshes_;
    std::vector<render::TextureHandle> textures_;
    std::vector<render::ShaderResourceViewHandle> views_;
    std::vector<Vertex> cpuVertices_;
    std::vector<std::uint32_t> cpuIndices_;
    std::size_t triangles_ = 0;
    Bounds bounds_;
};

} // namespace rtgi
