#include "scene/CMesh.h"

#include <algorithm>
#include <map>

#include "core/Error.h"
#include "model/Image.h"
#include "model/MeshOptimization.h"
#include "render/CRenderContext.h"

namespace rtgi {

render::VertexLayout staticMeshLayout() {
    render::VertexLayout l;
    l.attributes[0] = {render::VertexFormat::Float3, 0, offsetof(Vertex, position), 0};
    l.attributes[1] = {render::VertexFormat::Float3, 1, offsetof(Vertex, normal), 0};
    l.attributes[2] = {render::VertexFormat::Float2, 2, offsetof(Vertex, uv), 0};
    l.buffers[0] = {sizeof(Vertex), false};
    return l;
}

void CMesh::upload(RenderArrays& arrays, const MeshUploadOptions& options) {
    if (arrays.vertices.empty() || arrays.indices.empty()) throw Error(label_, "mesh has no triangles to upload");
    if (options.optimize) optimizeForRasterizer(arrays, label_);
    const std::vector<Vertex>& vertices = arrays.vertices;
    const std::vector<std::uint32_t>& indices = arrays.indices;
    vertices_ = device_.createBuffer({.size = vertices.size() * sizeof(Vertex), .bind = render::Bind::Vertex,
                                      .initialData = vertices.data(), .label = label_ + ".vertices"});
    indices_ = device_.createBuffer({.size = indices.size() * sizeof(std::uint32_t), .bind = render::Bind::Index,
                                     .initialData = indices.data(), .label = label_ + ".indices"});
    if (!vertices_ || !indices_) throw Error(label_, "the device could not create the mesh's buffers");
    triangles_ = indices.size() / 3;
    for (const Vertex& v : vertices) bounds_.add(v.position);
    cpuVertices_ = std::move(arrays.vertices);
    cpuIndices_ = std::move(arrays.indices);
}

std::shared_ptr<CMesh> CMesh::create(render::CRenderDevice& device, const MeshData& data, std::string label,
                                     const MeshUploadOptions& options) {
    std::shared_ptr<CMesh> m(new CMesh(device));
    m->label_ = std::move(label);
    RenderArrays arrays{data.vertices, data.indices, {{0, std::uint32_t(data.indices.size()), -1}}};
    m->upload(arrays, options);
    m->submeshes_.push_back({0, std::uint32_t(data.indices.size()), Material{}, {}, {}, {}});
    m->boundSubmeshes();
    return m;
}

std::shared_ptr<CMesh> CMesh::create(render::CRenderDevice& device, const C3DModel& model, std::string label,
                                     const MeshUploadOptions& options) {
    std::shared_ptr<CMesh> m(new CMesh(device));
    m->label_ = std::move(label);
    RenderArrays arrays = model.renderArrays();
    m->upload(arrays, options);

    // One GPU texture per distinct file, made on first use.
    std::map<int, render::ShaderResourceViewHandle> byTexture;
    auto diffuseView = [&](int textureIndex) -> render::ShaderResourceViewHandle {
        if (textureIndex < 0 || std::size_t(textureIndex) >= model.textures.size()) return {};
        if (auto it = byTexture.find(textureIndex); it != byTexture.end()) return it->second;
        const TextureRef& ref = model.textures[std::size_t(textureIndex)];
        CImage img = ref.found() ? loadImage(ref.path) : fallbackImage();
        // Rows top first, as the render interface takes them; the models' texture
        // coordinates (OBJ/3DS: v up from the bottom row) match its sampling convention.
        auto tex = device.createTexture({.width = std::uint32_t(img.width), .height = std::uint32_t(img.height),
                                         .mipLevels = render::kFullMipChain, .format = render::Format::RGBA8,
                                         .initialData = img.pixels.data(), .label = ref.name});
        if (!tex) return byTexture[textureIndex] = {};
        device.context().generateMips(tex);
        auto view = device.createShaderResourceView({.texture = tex});
        m->textures_.push_back(tex);
        m->views_.push_back(view);
        return byTexture[textureIndex] = view;
    };
    for (const DrawRange& r : arrays.ranges) {
        Submesh s{r.firstIndex, r.indexCount, {}, {}, {}, {}};
        if (r.material >= 0 && std::size_t(r.material) < model.materials.size()) {
            s.material = model.materials[std::size_t(r.material)];
            s.diffuse = diffuseView(s.material.texture(TextureRole::Diffuse));
        }
        if (s.indexCount) m->submeshes_.push_back(std::move(s));
    }
    m->boundSubmeshes();
    return m;
}

void CMesh::boundSubmeshes() {
    const std::size_t indexCount = cpuIndices_.size();
    for (Submesh& s : submeshes_) {
        s.bounds = {};
        s.chunks.clear();
        // Ranges past the index buffer are the device's to reject at draw time; a box is
        // made only of what exists, so a bad range never reads out of bounds here.
        const std::size_t end = std::min<std::size_t>(std::size_t(s.firstIndex) + s.indexCount, indexCount);
        for (std::size_t first = s.firstIndex; first < end; first += std::size_t(kChunkTriangles) * 3) {
            Chunk c{std::uint32_t(first), std::uint32_t(std::min<std::size_t>(kChunkTriangles * 3, end - first)), {}};
            for (std::size_t i = first; i < first + c.indexCount; ++i)
                if (cpuIndices_[i] < cpuVertices_.size()) c.bounds.add(cpuVertices_[cpuIndices_[i]].position);
            if (!c.bounds.empty()) {
                s.bounds.add(c.bounds.min);
                s.bounds.add(c.bounds.max);
            }
            s.chunks.push_back(c);
        }
    }
}

CMesh::~CMesh() {
    for (auto v : views_) device_.destroyShaderResourceView(v);
    for (auto t : textures_) device_.destroyTexture(t);
    if (vertices_) device_.destroyBuffer(vertices_);
    if (indices_) device_.destroyBuffer(indices_);
}

} // namespace rtgi
