#include "scene/CAnimatedMesh.h"

#include <algorithm>
#include <cctype>

#include "core/Error.h"
#include "core/ImageRows.h"
#include "core/Log.h"
#include "model/CMd2Model.h"
#include "model/Image.h"
#include "model/Md2Normals.h"
#include "model/TexturePaths.h"

namespace rtgi {

render::VertexLayout animatedMeshLayout() {
    render::VertexLayout l;
    using render::VertexFormat;
    l.attributes[0] = {VertexFormat::UInt1, 0, offsetof(Md2StaticVertex, sourceVertex), 0};
    l.attributes[1] = {VertexFormat::Float2, 2, offsetof(Md2StaticVertex, uv), 0};
    for (std::uint32_t c = 0; c < 4; ++c)
        l.attributes[2 + c] = {VertexFormat::Float4, 4 + c, std::uint32_t(offsetof(Md2Instance, modelView)) + 16 * c, 1};
    for (std::uint32_t c = 0; c < 3; ++c)
        l.attributes[6 + c] = {VertexFormat::Float4, 8 + c, std::uint32_t(offsetof(Md2Instance, normalMatrix)) + 16 * c, 1};
    l.attributes[9] = {VertexFormat::Float4, 11, offsetof(Md2Instance, frames), 1};
    for (std::uint32_t c = 0; c < 4; ++c)
        l.attributes[10 + c] = {VertexFormat::Float4, 12 + c, std::uint32_t(offsetof(Md2Instance, previousModelView)) + 16 * c, 1};
    l.attributes[14] = {VertexFormat::Float4, 3, offsetof(Md2Instance, previousFrames), 1};
    l.buffers[0] = {sizeof(Md2StaticVertex), false};
    l.buffers[1] = {sizeof(Md2Instance), true};
    return l;
}

namespace {

std::string lower(std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

constexpr const char* kImageExtensions[] = {".png", ".tga", ".bmp", ".jpg", ".jpeg"};

bool isImage(const std::filesystem::path& p) {
    const std::string e = lower(p.extension().string());
    return std::any_of(std::begin(kImageExtensions), std::end(kImageExtensions), [&](const char* x) { return e == x; });
}

std::filesystem::path sameStem(const std::filesystem::path& dir, const std::string& stemPath) {
    for (const char* e : kImageExtensions)
        if (auto p = resolveRelative(dir, stemPath + e); !p.empty()) return p;
    return {};
}

} // namespace

std::filesystem::path findMd2Skin(const C3DModel& model) {
    const std::filesystem::path file(model.sourceName), dir = file.parent_path();
    for (const TextureRef& t : model.textures) {
        if (t.found() && lower(t.path.extension().string()) != ".pcx") return t.path;
        std::string name = t.name;
        std::replace(name.begin(), name.end(), '\\', '/');
        const std::filesystem::path n(name);
        const std::string stem = (n.parent_path() / n.stem()).string();
        if (auto p = sameStem(dir, stem); !p.empty()) return p;
        if (auto p = sameStem(dir, n.stem().string()); !p.empty()) return p;   // path from the author's disk
    }
    if (file.empty()) return {};
    if (auto p = sameStem(dir, file.stem().string()); !p.empty()) return p;
    std::error_code ec;
    std::vector<std::filesystem::path> candidates;
    const std::string prefix = lower(file.stem().string());
    for (const auto& e : std::filesystem::directory_iterator(dir.empty() ? "." : dir, ec))
        if (e.is_regular_file(ec) && isImage(e.path()) && lower(e.path().stem().string()).starts_with(prefix))
            candidates.push_back(e.path());
    std::sort(candidates.begin(), candidates.end());
    return candidates.empty() ? std::filesystem::path{} : candidates.front();
}

std::shared_ptr<CAnimatedMesh> CAnimatedMesh::create(render::CRenderDevice& device, const C3DModel& model,
                                                     std::string label) {
    if (!model.keyframes || model.keyframes->frames.empty())
        throw Error(label, "not a keyframed (MD2) model: nothing to animate");
    const Md2Frames& kf = *model.keyframes;
    if (kf.sourceVertex.size() != model.vertices.size() || kf.sourceVertexCount == 0)
        throw Error(label, "keyframes do not match the model's vertices");
    std::shared_ptr<CAnimatedMesh> m(new CAnimatedMesh(device));
    m->label_ = std::move(label);
    m->keyframes_ = kf;
    m->animations_ = model.animations;
    if (m->animations_.empty()) m->animations_.push_back({"frames", 0, int(kf.frames.size())});
    const std::string& L = m->label_;

    // Static stream and indices.
    RenderArrays arrays = model.renderArrays();
    std::vector<Md2StaticVertex> sv(arrays.vertices.size());
    m->uvs_.resize(arrays.vertices.size());
    for (std::size_t i = 0; i < sv.size(); ++i) {
        sv[i] = {kf.sourceVertex[i], arrays.vertices[i].uv};
        m->uvs_[i] = arrays.vertices[i].uv;
    }
    if (sv.empty() || arrays.indices.empty()) throw Error(L, "model has no triangles to draw");
    m->vertices_ = device.createBuffer({.size = sv.size() * sizeof(Md2StaticVertex), .bind = render::Bind::Vertex,
                                        .initialData = sv.data(), .label = L + ".md2.vertices"});
    m->indices_ = device.createBuffer({.size = arrays.indices.size() * 4, .bind = render::Bind::Index,
                                       .initialData = arrays.indices.data(), .label = L + ".md2.indices"});
    m->triangles_ = arrays.indices.size() / 3;
    m->cpuIndices_ = std::move(arrays.indices);

    // Frames: packed bytes, linear texel order, W texels a row.
    const std::uint32_t maxSize = device.info().limits.maxTextureSize;
    const std::uint64_t texels = std::uint64_t(kf.sourceVertexCount) * kf.frames.size();
    m->frameWidth_ = std::uint32_t(std::min<std::uint64_t>({4096, maxSize, texels}));
    const std::uint64_t rows = (texels + m->frameWidth_ - 1) / m->frameWidth_;
    if (rows > maxSize || kf.frames.size() > maxSize)
        throw Error(L, std::to_string(kf.frames.size()) + " frames of " + std::to_string(kf.sourceVertexCount) +
                           " vertices do not fit the device's " + std::to_string(maxSize) + "-texel textures");
    std::vector<std::uint8_t> packed(std::size_t(rows) * m->frameWidth_ * 4, 0);
    std::vector<glm::vec4> params(2 * kf.frames.size());
    for (std::size_t f = 0; f < kf.frames.size(); ++f) {
        const Md2Frame& fr = kf.frames[f];
        if (fr.packed.size() != 4 * std::size_t(kf.sourceVertexCount)) throw Error(L, "frame " + fr.name + " has the wrong size");
        std::copy(fr.packed.begin(), fr.packed.end(), packed.begin() + std::ptrdiff_t(f * fr.packed.size()));
        params[2 * f] = glm::vec4(fr.scale, 0.0f);
        params[2 * f + 1] = glm::vec4(fr.translate, 0.0f);
        for (std::uint32_t v = 0; v < kf.sourceVertexCount; ++v) {
            const std::uint8_t* q = &fr.packed[4 * std::size_t(v)];
            m->bounds_.add(glm::vec3(q[0], q[1], q[2]) * fr.scale + fr.translate);
        }
    }
    std::vector<glm::vec4> normals(kMd2NormalCount);
    for (int i = 0; i < kMd2NormalCount; ++i) normals[std::size_t(i)] = glm::vec4(md2Normal(i), 0.0f);
    // The shader's texelFetch(ivec2(x, y)) counts y from the bottom row, as texture
    // coordinates do; the device takes rows top first, so both tables go up reversed.
    const std::vector<std::uint8_t> packedRows = flipRows(packed, int(m->frameWidth_), int(rows), 4);
    const std::vector<glm::vec4> paramRows = flipRows(params, 2, int(kf.frames.size()));
    m->frames_ = device.createTexture({.width = m->frameWidth_, .height = std::uint32_t(rows), .format = render::Format::RGBA8,
                                       .initialData = packedRows.data(), .label = L + ".md2.frames"});
    m->params_ = device.createTexture({.width = 2, .height = std::uint32_t(kf.frames.size()), .format = render::Format::RGBA32F,
                                       .initialData = paramRows.data(), .label = L + ".md2.frameParams"});
    m->normals_ = device.createTexture({.width = kMd2NormalCount, .height = 1, .format = render::Format::RGBA32F,
                                        .initialData = normals.data(), .label = L + ".md2.normals"});
    if (!m->vertices_ || !m->indices_ || !m->frames_ || !m->params_ || !m->normals_)
        throw Error(L, "the device could not create the animated mesh's resources");
    m->framesView_ = device.createShaderResourceView({.texture = m->frames_});
    m->paramsView_ = device.createShaderResourceView({.texture = m->params_});
    m->normalsView_ = device.createShaderResourceView({.texture = m->normals_});
    m->pointSampler_ = device.createSampler({.minFilter = render::Filter::Nearest, .magFilter = render::Filter::Nearest,
                                             .addressU = render::AddressMode::ClampToEdge,
                                             .addressV = render::AddressMode::ClampToEdge, .label = L + ".md2.point"});

    // Skin: MD2's t grows downwards from the image's top, while the render interface
    // samples v = 0 at the bottom row. The skin goes up with its rows reversed, so t used
    // as v still lands on the row it names (reversing t in the shader would round
    // differently).
    const std::filesystem::path skinFile = findMd2Skin(model);
    CImage img;
    if (skinFile.empty()) {
        logWarning(L + ": no skin found beside the model (MD2 names " +
                   (model.textures.empty() ? std::string("none") : model.textures.front().name) +
                   "); using the fallback checker");
        img = fallbackImage();
    } else {
        img = loadImage(skinFile);
    }
    const std::vector<std::uint8_t> skinRows = flipRows(img.pixels, img.width, img.height, 4);
    m->skinFallback_ = img.fallback;
    m->skinPath_ = skinFile.string();
    m->skinTexture_ = device.createTexture({.width = std::uint32_t(img.width), .height = std::uint32_t(img.height),
                                            .mipLevels = render::kFullMipChain, .format = render::Format::RGBA8,
                                            .initialData = skinRows.data(), .label = L + ".skin"});
    if (m->skinTexture_) {
        device.context().generateMips(m->skinTexture_);
        m->skinView_ = device.createShaderResourceView({.texture = m->skinTexture_});
    }

    for (const DrawRange& r : arrays.ranges) {
        Submesh s{r.firstIndex, r.indexCount, {}};
        if (r.material >= 0 && std::size_t(r.material) < model.materials.size()) s.material = model.materials[std::size_t(r.material)];
        // Every MD2 triangle wears the skin, whatever the file's skin list says.
        s.material.textures[int(TextureRole::Diffuse)] = m->skinView_ ? 0 : -1;
        if (s.indexCount) m->submeshes_.push_back(std::move(s));
    }
    return m;
}

AnimationState CAnimatedMesh::playDefault(const AnimationOptions& options) const {
    for (const auto& a : animations_)
        if (a.name == "stand") return play("stand", options);
    return play(animations_.front().name, options);
}

void CAnimatedMesh::bind(render::CRenderContext& ctx, render::SamplerHandle skinSampler) const {
    ctx.setVertexBuffer(0, vertices_);
    ctx.setIndexBuffer(indices_);
    ctx.setShaderResource(Md2Slot::Frames, framesView_, pointSampler_);
    ctx.setShaderResource(Md2Slot::FrameParams, paramsView_, pointSampler_);
    ctx.setShaderResource(Md2Slot::Normals, normalsView_, pointSampler_);
    ctx.setShaderResource(Slot::DiffuseMap, skinView_, skinSampler);
}

void CAnimatedMesh::interpolate(const AnimationSample& s, std::vector<Vertex>& out) const {
    thread_local std::vector<glm::vec3> p, n;
    interpolateMd2(keyframes_, s.frameA, s.frameB, s.blend, p, n);
    out.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = {p[i], n[i], uvs_[i]};
}

void CAnimatedMesh::interpolatePositions(const AnimationSample& s, std::vector<glm::vec3>& out) const {
    thread_local std::vector<glm::vec3> n;
    interpolateMd2(keyframes_, s.frameA, s.frameB, s.blend, out, n);
}

CAnimatedMesh::~CAnimatedMesh() {
    for (auto v : {framesView_, paramsView_, normalsView_, skinView_})
        if (v) device_.destroyShaderResourceView(v);
    for (auto t : {frames_, params_, normals_, skinTexture_})
        if (t) device_.destroyTexture(t);
    if (pointSampler_) device_.destroySampler(pointSampler_);
    if (vertices_) device_.destroyBuffer(vertices_);
    if (indices_) device_.destroyBuffer(indices_);
}

} // namespace rtgi
