#pragma once
// An MD2 (keyframed) model on the GPU, drawn instanced with the keyframes interpolated in
// the vertex shader (shaders/gbuffer_md2.vert, shaders/include/md2.glsl).
//
//     auto sydney = CAnimatedMesh::create(device, loadModel("sydney.md2"), "sydney");
//     node.addEntity({.animated = sydney, .animation = sydney->play("run", {.startTime = t})});
//     // CBasicSceneManager::drawAnimated groups entities by mesh: one instanced draw each.
//
// GPU layout. Every frame goes up once, as the file stores it; per frame per instance the
// CPU sends only an instance record.
//
//   static stream (vertex buffer 0, 12 bytes a render vertex, locations 0 and 2):
//       uint sourceVertex (UInt1)  the MD2 vertex whose frame data this vertex takes
//       vec2 uv          (Float2)  s / skinwidth, t / skinheight
//     MD2 splits a source vertex where its texture coordinates differ, so several render
//     vertices read the same frame data (Md2Frames::sourceVertex).
//   instance stream (vertex buffer 1, per instance, 208 bytes, locations 3..15): Md2Instance
//       mat4 modelView (4 x Float4), normal matrix columns (3 x Float4), vec4 frames =
//       (frameA, frameB, blend, 0); frame indices as floats are exact up to 2^24; the last
//       frame's model-view and frames (motion vectors).
//   md2Frames (texture slot 1, RGBA8, width W = min(4096, max texture size)): the packed
//       bytes (x, y, z, normal index) of source vertex s in frame f at texel
//       k = f * sourceVertexCount + s, (k % W, k / W). RGBA8 is normalised, so the shader
//       reads round(texel * 255): exact, and the interface needs no integer texture
//       format. 4 bytes a vertex a frame: sydney.md2 (342 x 198) is 265 KiB.
//   md2FrameParams (slot 2, RGBA32F, 2 x frameCount): row f = (scale, translate) of frame
//       f. A texture, not a uniform array: 1024 frames x 2 vec4 = 32 KiB would exceed the
//       16 KiB uniform block size a driver may stop at.
//   md2Normals (slot 3, RGBA32F, 162 x 1): the normal table of Md2Normals.h.
//   Object block (per mesh, per draw): material as for static meshes; flags.x = textured,
//       flags.y = sourceVertexCount.
//   skin: diffuse slot 0, rows as in the image file (MD2's t grows downwards, as rows do).
//
// The vertex shader decodes frames a and b (position = byte * scale + translate, normal
// from the table), mixes them by blend and renormalises the normal, exactly as
// interpolateMd2 (model/CMd2Model.h) does on the CPU. Static meshes (CMesh) carry none of
// this.
//
// Skins. MD2 files name PCX skins, which OpenImageIO 2.4 cannot read. For each skin name
// the first of: the file itself if it is not PCX, then the same stem with .png, .tga, .bmp,
// .jpg or .jpeg beside the model. Files naming no skin (the assimp test models) take
// <model stem>.<image extension>, then the first image file beside the model whose stem
// starts with the model's (faerie.md2 -> faerie2.bmp). Nothing found: a warning and the
// fallback checker (model/Image.h).
//
// The CPU path (AnimationPath::Cpu) keeps everything needed to interpolate on the CPU
// (interpolate()) and draws through the static pipeline; it is the reference and the
// fallback.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "model/C3DModel.h"
#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"
#include "scene/MD2Animation.h"
#include "scene/SceneConstants.h"

namespace rtgi {

// Texture slots of the MD2 pipeline beside Slot::DiffuseMap (values: slots.glsl).
namespace Md2Slot {
inline constexpr std::uint32_t Frames = RTGI_TEX_MD2_FRAMES;
inline constexpr std::uint32_t FrameParams = RTGI_TEX_MD2_FRAME_PARAMS;
inline constexpr std::uint32_t Normals = RTGI_TEX_MD2_NORMALS;
} // namespace Md2Slot

struct Md2StaticVertex {
    std::uint32_t sourceVertex = 0;
    glm::vec2 uv{0.0f};
};
static_assert(sizeof(Md2StaticVertex) == 12);

struct Md2Instance {
    glm::mat4 modelView{1.0f};
    glm::vec4 normalMatrix[3]{{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}};
    glm::vec4 frames{0.0f};   // frameA, frameB, blend, 0
    // The last frame's, for the G-buffer's motion vectors; equal to the current ones when
    // nothing moved.
    glm::mat4 previousModelView{1.0f};
    glm::vec4 previousFrames{0.0f};
};
static_assert(sizeof(Md2Instance) == 208);

// Vertex buffer 0: Md2StaticVertex per vertex; buffer 1: Md2Instance per instance.
render::VertexLayout animatedMeshLayout();

// How animated entities are drawn: keyframes interpolated in the vertex shader (default),
// or on the CPU and re-uploaded every frame (the reference, a fallback).
enum class AnimationPath { Gpu, Cpu };

class CAnimatedMesh {
public:
    // Throws rtgi::Error when the model has no keyframes or the device refuses a resource.
    static std::shared_ptr<CAnimatedMesh> create(render::CRenderDevice& device, const C3DModel& model,
                                                 std::string label);
    ~CAnimatedMesh();
    CAnimatedMesh(const CAnimatedMesh&) = delete;
    CAnimatedMesh& operator=(const CAnimatedMesh&) = delete;

    // An animation by name; throws rtgi::Error naming the model and the names it has.
    AnimationState play(std::string_view name, const AnimationOptions& options = {}) const {
        return playMd2Animation(animations_, name, label_, options);
    }
    // "stand" if the model has it, else its first animation.
    AnimationState playDefault(const AnimationOptions& options = {}) const;
    const std::vector<Animation>& animations() const { return animations_; }

    // One draw range per material. Material::texture(Diffuse) >= 0 means the skin applies.
    struct Submesh {
        std::uint32_t firstIndex = 0, indexCount = 0;
        Material material;
    };
    const std::vector<Submesh>& submeshes() const { return submeshes_; }
    // Binds vertex buffer 0, the index buffer and the frame, parameter, normal and skin
    // textures; the caller binds the instance stream (buffer 1) and the object constants,
    // then draws each submesh instanced (CBasicSceneManager::drawAnimated).
    void bind(render::CRenderContext& ctx, render::SamplerHandle skinSampler) const;

    // CPU reference: every render vertex (position, normal, uv) for this sample.
    void interpolate(const AnimationSample& s, std::vector<Vertex>& out) const;
    // The positions alone (what a BVH refit needs), same order and values.
    void interpolatePositions(const AnimationSample& s, std::vector<glm::vec3>& out) const;
    // The index buffer's contents, 3 a triangle into the render vertices.
    const std::vector<std::uint32_t>& cpuIndices() const { return cpuIndices_; }

    render::BufferHandle vertexBuffer() const { return vertices_; }
    render::BufferHandle indexBuffer() const { return indices_; }
    render::ShaderResourceViewHandle skin() const { return skinView_; }
    bool skinIsFallback() const { return skinFallback_; }
    const std::string& skinPath() const { return skinPath_; }
    std::uint32_t frameCount() const { return std::uint32_t(keyframes_.frames.size()); }
    std::uint32_t sourceVertexCount() const { return keyframes_.sourceVertexCount; }
    std::uint32_t vertexCount() const { return std::uint32_t(uvs_.size()); }
    std::uint32_t frameTextureWidth() const { return frameWidth_; }
    std::size_t triangleCount() const { return triangles_; }
    const Md2Frames& keyframes() const { return keyframes_; }
    // Over every frame, so culling and camera placement hold whatever frame plays.
    const Bounds& bounds() const { return bounds_; }
    const std::string& label() const { return label_; }

private:
    explicit CAnimatedMesh(render::CRenderDevice& device) : device_(device) {}

    render::CRenderDevice& device_;
    std::string label_;
    Md2Frames keyframes_;
    std::vector<glm::vec2> uvs_;
    std::vector<Animation> animations_;
    std::vector<Submesh> submeshes_;
    render::BufferHandle vertices_, indices_;
    render::TextureHandle frames_, params_, normals_, skinTexture_;
    render::ShaderResourceViewHandle framesView_, paramsView_, normalsView_, skinView_;
    render::SamplerHandle pointSampler_;
    std::uint32_t frameWidth_ = 0;
    std::size_t triangles_ = 0;
    std::vector<std::uint32_t> cpuIndices_;
    bool skinFallback_ = true;
    std::string skinPath_;
    Bounds bounds_;
};

// Where the skin of an MD2 model is found (see the top of this file); empty if nowhere.
std::filesystem::path findMd2Skin(const C3DModel& model);

} // namespace rtgi
