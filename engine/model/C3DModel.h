#pragma once
// C3DModel: the in-memory form of every loaded model (thesis 4.2.2).
//
// A model is flat arrays, ready for the GPU: one vertex array (position, normal, texture
// coordinate, interleaved), meshes that index into it (one material each), the materials,
// and the textures the materials name (paths resolved, images not loaded). Keyframed
// formats (MD2) also keep every frame compressed; see Md2Frames below.
//
//     rtgi::C3DModel m = rtgi::loadModel("scenes/sponza/sponza.obj");   // ModelFactory.h
//     std::printf("%s\n", m.summary().c_str());    // "obj: 1 meshes, 66450 triangles, ..."
//     rtgi::RenderArrays a = m.renderArrays();     // one VBO + one IBO + draw ranges
//     for (auto& r : a.ranges) draw(r.firstIndex, r.indexCount, m.materials[r.material]);
//
// The loaders (C3dsModel, CObjModel, CMd2Model) derive from C3DModel only to give the
// thesis's names a home; they add no data, so slicing one into a C3DModel loses nothing.
#include <array>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "model/ModelFormat.h"

namespace rtgi {

// Texture slots a material may fill. Count is the array size, not a role.
enum class TextureRole : int { Diffuse, Ambient, Specular, Bump, Opacity, Count };
constexpr int kTextureRoleCount = static_cast<int>(TextureRole::Count);
const char* toString(TextureRole role);

// A texture a material refers to. `name` is as written in the file; `path` is where it
// was found on disk (relative to the model file, matched case-insensitively), empty when
// it was not found or the model came from memory. Load pixels with loadImage (Image.h).
struct TextureRef {
    std::string name;
    std::filesystem::path path;
    bool found() const { return !path.empty(); }
};

struct Material {
    std::string name;
    glm::vec3 ambient{0.2f};
    glm::vec3 diffuse{0.8f};
    glm::vec3 specular{0.0f};
    float shininess = 0.0f;  // Phong exponent, OBJ Ns scale (0..1000)
    float opacity = 1.0f;    // 1 = opaque
    int illum = 2;           // OBJ illumination model, 2 for other formats
    bool twoSided = false;
    // Index into C3DModel::textures per role, -1 when the slot is empty.
    std::array<int, kTextureRoleCount> textures{-1, -1, -1, -1, -1};
    int texture(TextureRole r) const { return textures[static_cast<int>(r)]; }
};

// 32 bytes: the layout the renderer uploads as is (position at 0, normal at 12, uv at 24).
struct Vertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec2 uv{0.0f};
};
static_assert(sizeof(Vertex) == 32, "Vertex must stay tightly packed for upload");

// Triangles that share a material. Indices point into C3DModel::vertices.
struct Mesh {
    std::string name;
    int material = -1;  // index into C3DModel::materials, -1 = default material
    std::vector<std::uint32_t> indices;
    std::size_t triangleCount() const { return indices.size() / 3; }
};

struct Bounds {
    glm::vec3 min{std::numeric_limits<float>::max()};
    glm::vec3 max{std::numeric_limits<float>::lowest()};
    bool empty() const { return min.x > max.x; }
    void add(const glm::vec3& p) { min = glm::min(min, p); max = glm::max(max, p); }
};

struct Camera {
    std::string name;
    glm::vec3 position{0.0f}, target{0.0f, 0.0f, -1.0f};
    float roll = 0.0f;       // degrees
    float lensMm = 50.0f;    // focal length as 3DS stores it
};

struct Light {
    std::string name;
    glm::vec3 position{0.0f};
    glm::vec3 color{1.0f};
};

// A named range of keyframes: frames [first, first + count).
struct Animation {
    std::string name;
    int first = 0;
    int count = 0;
};

// MD2 keyframes, kept as the file stores them so the GPU can decode them: per frame a
// scale and translate and 4 bytes a source vertex (x, y, z, normal index into the
// 162-entry table of Md2Normals.h). position = byte * scale + translate.
// C3DModel::vertices are frame 0 decoded; vertex i takes frame data from source vertex
// sourceVertex[i] (MD2 splits a vertex where its texture coordinates differ).
struct Md2Frame {
    std::string name;
    glm::vec3 scale{1.0f}, translate{0.0f};
    std::vector<std::uint8_t> packed;  // 4 * sourceVertexCount
};
struct Md2Frames {
    std::uint32_t sourceVertexCount = 0;
    std::vector<std::uint32_t> sourceVertex;  // one per C3DModel vertex
    std::vector<Md2Frame> frames;
};

// What the renderer uploads: the vertices as is, all meshes' indices in one array, and
// one draw range per mesh.
struct DrawRange {
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    int material = -1;
};
struct RenderArrays {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<DrawRange> ranges;
};

class C3DModel {
public:
    std::optional<ModelFormat> format;  // the file's (ModelFormat.h); nothing for a model built in code
    std::string sourceName;  // file path or buffer name, for messages
    std::vector<Vertex> vertices;
    std::vector<Mesh> meshes;
    std::vector<Material> materials;
    std::vector<TextureRef> textures;
    std::vector<Camera> cameras;
    std::vector<Light> lights;
    std::vector<Animation> animations;
    std::optional<Md2Frames> keyframes;

    std::size_t triangleCount() const;
    std::size_t vertexCount() const { return vertices.size(); }
    // 1 for static formats.
    std::size_t frameCount() const { return keyframes ? keyframes->frames.size() : 1; }
    Bounds bounds() const;
    // One line, stable across runs and platforms (counts, bounds to 4 decimals).
    std::string summary() const;
    RenderArrays renderArrays() const;
    // Checks the invariants every loader promises: indices < vertex count, a multiple of
    // 3, material ids in range, finite positions. Throws rtgi::Error naming the first
    // broken one. Tests and fuzzers call it on every loaded model.
    void validate() const;
};

} // namespace rtgi
