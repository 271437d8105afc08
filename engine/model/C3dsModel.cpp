#include "model/C3dsModel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/Log.h"
#include "core/ParallelFor.h"
#include "model/LoadLimits.h"
#include "model/Normals.h"
#include "model/detail/ByteReader.h"
#include "model/detail/Scratch.h"

namespace rtgi {

namespace {

using detail::ByteReader;

enum : std::uint16_t {
    kMain = 0x4D4D, kEditor = 0x3D3D, kObject = 0x4000, kTriMesh = 0x4100,
    kVertices = 0x4110, kFaces = 0x4120, kFaceMaterial = 0x4130, kUVs = 0x4140,
    kSmoothing = 0x4150, kLocalMatrix = 0x4160, kLight = 0x4600, kCamera = 0x4700,
    kMaterial = 0xAFFF, kMatName = 0xA000, kAmbient = 0xA010, kDiffuse = 0xA020,
    kSpecular = 0xA030, kShininess = 0xA040, kShinStrength = 0xA041, kTransparency = 0xA050,
    kTwoSided = 0xA081, kTexMap = 0xA200, kSpecMap = 0xA204, kOpacMap = 0xA210,
    kBumpMap = 0xA230, kMapName = 0xA300, kColorF = 0x0010, kColorB = 0x0011,
    kColorLinB = 0x0012, kColorLinF = 0x0013, kPercentI = 0x0030, kPercentF = 0x0031,
};

struct FaceGroup {
    std::string material;
    std::vector<std::uint16_t> faces;
};

struct RawMesh {
    std::string name;
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    std::vector<std::uint32_t> faces;  // 3 per face
    std::uint64_t facesAt = 0;         // byte offset, for messages
    std::vector<std::uint32_t> smoothing;
    std::vector<FaceGroup> groups;
};

struct RawMaterial {
    Material m;
    std::string maps[kTextureRoleCount];
};

struct Frame {
    std::uint16_t id;
    std::uint64_t end;  // children end here
};

// One 3DS mesh's share of the model before it is placed: its vertices, and one mesh a
// material it uses (in order of first use) with indices into those vertices.
struct MeshPart {
    std::vector<Vertex> vertices;
    std::vector<Mesh> meshes;
};

// The calling thread's parts, reused from one load to the next like other scratch. Each
// part is below the keep limit (a mesh has at most 3 * 65535 corners), so the limit is
// applied to all of them together: a file of many meshes must not pin its vertices.
struct PartScratch {
    std::vector<MeshPart> parts;
    void trim() {
        std::size_t bytes = 0;
        for (const MeshPart& p : parts) bytes += p.vertices.capacity() * sizeof(Vertex);
        if (bytes > detail::kKeepBytes) std::vector<MeshPart>().swap(parts);
    }
};

// A worker's temporaries for one mesh.
struct BuildScratch {
    std::vector<glm::vec3> cornerNormals;
    std::vector<int> faceMaterial;
    std::vector<std::uint32_t> index, head, next;
    void trim() {
        detail::releaseIfHuge(cornerNormals);
        detail::releaseIfHuge(faceMaterial);
        detail::releaseIfHuge(index);
        detail::releaseIfHuge(head);
        detail::releaseIfHuge(next);
    }
};

// Vertices: one per (3DS vertex, normal bits); equal normals share a vertex. Each 3DS
// vertex chains the output vertices made from it (newest first), so a corner compares its
// normal with the few already there: linear, and all arrays are per mesh and reused.
// Writes index[i], the part's vertex of corner i.
void dedupe(const RawMesh& m, const glm::vec3* normals, BuildScratch& s, std::vector<Vertex>& vertices,
            std::uint32_t* index) {
    constexpr std::uint32_t kNone = 0xFFFFFFFFu;
    // Chains longer than this (a hostile star of distinct normals at one vertex) stop
    // being searched: a corner then gets a vertex of its own, which is still correct.
    constexpr int kChainLimit = 64;
    s.head.assign(m.positions.size(), kNone);
    std::uint32_t* head = s.head.data();
    std::uint32_t* next = detail::atLeast(s.next, m.faces.size());
    vertices.clear();
    // Every vertex comes from a corner: reserving all corners' worth costs address space
    // (untouched pages are never faulted in) and saves the regrowth copies.
    vertices.reserve(m.faces.size());
    for (std::size_t i = 0; i < m.faces.size(); ++i) {
        const glm::vec3& n = normals[i];
        const std::uint32_t p = m.faces[i];
        std::uint32_t v = head[p];
        int depth = 0;
        while (v != kNone && depth < kChainLimit && std::memcmp(&vertices[v].normal, &n, sizeof n) != 0) {
            v = next[v];
            ++depth;
        }
        if (v == kNone || depth == kChainLimit) {
            v = std::uint32_t(vertices.size());
            next[v] = head[p];
            head[p] = v;
            // Filled in place: a Vertex built on the stack and copied in would be read back
            // with one wide load after narrow stores, which stalls (store forwarding).
            Vertex& vx = vertices.emplace_back();
            vx.position = m.positions[p];
            vx.normal = n;
            if (p < m.uvs.size()) vx.uv = m.uvs[p];
        }
        index[i] = v;
    }
}

// Normals, vertices and per-material index lists of one mesh whose faces were checked;
// groupMaterial holds the material of each of its face groups. Faces in no group take the
// default material. Safe on any thread: it reads only m and writes only part.
void buildMesh(const RawMesh& m, const std::vector<int>& groupMaterial, MeshPart& part) {
    part.vertices.clear();
    part.meshes.clear();
    const std::size_t nf = m.faces.size() / 3;
    if (nf == 0) return;
    detail::ScratchLease<BuildScratch> s;
    computeCornerNormals(m.positions, m.faces, m.smoothing, SmoothingMode::Bitmask, s->cornerNormals);
    std::vector<int>& faceMaterial = s->faceMaterial;
    faceMaterial.assign(nf, -1);
    for (std::size_t g = 0; g < m.groups.size(); ++g)
        for (auto f : m.groups[g].faces) faceMaterial[f] = groupMaterial[g];
    std::uint32_t* index = detail::atLeast(s->index, m.faces.size());
    dedupe(m, s->cornerNormals.data(), *s, part.vertices, index);
    std::vector<int> used;
    for (int fm : faceMaterial) {
        bool seen = false;
        for (int u : used) seen |= u == fm;
        if (!seen) used.push_back(fm);
    }
    for (int u : used) {
        Mesh out;
        out.name = m.name;
        out.material = u;
        out.indices.reserve(3 * std::size_t(std::count(faceMaterial.begin(), faceMaterial.end(), u)));
        for (std::size_t f = 0; f < nf; ++f)
            if (faceMaterial[f] == u) out.indices.insert(out.indices.end(), {index[3 * f], index[3 * f + 1], index[3 * f + 2]});
        part.meshes.push_back(std::move(out));
    }
}

class Parser {
public:
    Parser(std::span<const std::byte> data, const std::string& name, const LoadOptions& opt, C3DModel& out)
        : r_(data, name), opt_(opt), out_(out) {}

    void run() {
        if (r_.size() < 6) r_.fail(0, "file too short for a 3DS chunk");
        if (r_.u16(0) != kMain) r_.fail(0, "not a 3DS file (main chunk 0x4D4D missing)");
        walk();
        opt_.report(0.8f);
        build();
        opt_.report(1.0f);
    }

private:
    ByteReader r_;
    const LoadOptions& opt_;
    C3DModel& out_;
    std::vector<RawMesh> meshes_;
    std::vector<RawMaterial> materials_;
    std::string objectName_;
    glm::vec3* colour_ = nullptr;  // where a colour chunk goes
    float* percent_ = nullptr;     // where a percentage chunk goes
    bool percentIsTransparency_ = false;
    std::string* mapName_ = nullptr;

    static bool isEmpty(const RawMesh& m) {
        return m.positions.empty() && m.uvs.empty() && m.faces.empty() && m.smoothing.empty() && m.groups.empty();
    }
    RawMesh& mesh(std::uint64_t at) {
        if (meshes_.empty()) r_.fail(at, "mesh data outside a triangle mesh");
        return meshes_.back();
    }
    RawMaterial& material(std::uint64_t at) {
        if (materials_.empty()) r_.fail(at, "material data outside a material");
        return materials_.back();
    }

    void walk() {
        // The top chunk's length may exceed the file in files written by some tools;
        // clamp only that one (children are still checked against it strictly).
        std::uint64_t mainLen = r_.u32(2);
        if (mainLen < 6) r_.fail(2, "main chunk length " + std::to_string(mainLen) + " is below 6");
        std::uint64_t mainEnd = mainLen > r_.size() ? r_.size() : mainLen;
        std::vector<Frame> stack{{kMain, mainEnd}};
        std::uint64_t pos = 6;
        std::size_t chunks = 0;
        while (!stack.empty()) {
            Frame& top = stack.back();
            if (pos >= top.end) {
                pos = top.end;
                stack.pop_back();
                continue;
            }
            if (top.end - pos < 6) r_.fail(pos, "chunk header truncated by its parent");
            std::uint16_t id = r_.u16(pos);
            std::uint64_t len = r_.u32(pos + 2);
            if (len < 6) r_.fail(pos + 2, "chunk length " + std::to_string(len) + " is below 6");
            if (len > top.end - pos)
                r_.fail(pos + 2, "chunk 0x" + hex(id) + " length " + std::to_string(len) +
                                     " runs past its parent (" + std::to_string(top.end - pos) + " bytes left)");
            const std::uint64_t data = pos + 6, end = pos + len;
            if ((++chunks & 1023) == 0) {
                opt_.checkCancel(r_.name());
                opt_.report(0.8f * float(double(pos) / double(r_.size())));
            }
            std::uint64_t children = chunk(top.id, id, data, end);
            if (children != kLeaf) {
                if (stack.size() >= limits::k3dsMaxChunkDepth)
                    r_.fail(pos, "chunks nested deeper than " + std::to_string(limits::k3dsMaxChunkDepth));
                stack.push_back({id, end});
                pos = children;
            } else {
                pos = end;
            }
        }
    }

    static constexpr std::uint64_t kLeaf = ~std::uint64_t(0);

    static std::string hex(std::uint16_t id) {
        char b[8];
        std::snprintf(b, sizeof b, "%04X", unsigned(id));
        return b;
    }

    glm::vec3 vec3(std::uint64_t at, const char* what) {
        return {r_.finite(at, what), r_.finite(at + 4, what), r_.finite(at + 8, what)};
    }

    // Handles one chunk; returns where its children start, or kLeaf.
    std::uint64_t chunk(std::uint16_t parent, std::uint16_t id, std::uint64_t at, std::uint64_t end) {
        switch (id) {
        case kEditor:
            return parent == kMain ? at : kLeaf;
        case kObject: {
            if (parent != kEditor) return kLeaf;
            std::uint64_t next;
            objectName_ = r_.cstring(at, end, next);
            return next;
        }
        case kTriMesh:
            if (parent != kObject) return kLeaf;
            // A mesh that got no data adds nothing to the model; the next one takes its
            // place, so a file of empty mesh chunks (6 bytes each) costs no memory.
            if (meshes_.empty() || !isEmpty(meshes_.back())) meshes_.emplace_back();
            meshes_.back().name = objectName_;
            return at;
        case kVertices: {
            if (parent != kTriMesh) return kLeaf;
            RawMesh& m = mesh(at);
            std::uint64_t n = r_.u16(at);
            if (2 + n * 12 > end - at) r_.fail(at, "vertex count " + std::to_string(n) + " exceeds its chunk");
            if (!m.positions.empty()) r_.fail(at, "second vertex list in one mesh");
            m.positions.resize(n);
            r_.finiteRecords<3>(at + 2, n, "vertex coordinate",
                                [&](std::uint64_t i, const float* v) { m.positions[i] = {v[0], v[1], v[2]}; });
            return kLeaf;
        }
        case kUVs: {
            if (parent != kTriMesh) return kLeaf;
            RawMesh& m = mesh(at);
            std::uint64_t n = r_.u16(at);
            if (2 + n * 8 > end - at) r_.fail(at, "texture coordinate count " + std::to_string(n) + " exceeds its chunk");
            m.uvs.resize(n);
            r_.finiteRecords<2>(at + 2, n, "texture coordinate",
                                [&](std::uint64_t i, const float* v) { m.uvs[i] = {v[0], v[1]}; });
            return kLeaf;
        }
        case kLocalMatrix:
            if (parent != kTriMesh) return kLeaf;
            if (end - at < 48) r_.fail(at, "local matrix needs 48 bytes");
            for (int i = 0; i < 12; ++i) r_.finite(at + 4 * std::uint64_t(i), "matrix element");
            return kLeaf;
        case kFaces: {
            if (parent != kTriMesh) return kLeaf;
            RawMesh& m = mesh(at);
            std::uint64_t n = r_.u16(at);
            if (2 + n * 8 > end - at) r_.fail(at, "face count " + std::to_string(n) + " exceeds its chunk");
            if (!m.faces.empty()) r_.fail(at, "second face list in one mesh");
            m.faces.resize(n * 3);
            m.facesAt = at;
            for (std::uint64_t i = 0; i < n; ++i)
                for (int k = 0; k < 3; ++k) m.faces[3 * i + k] = r_.u16(at + 2 + 8 * i + 2 * std::uint64_t(k));
            return at + 2 + n * 8;  // then material groups and smoothing
        }
        case kFaceMaterial: {
            if (parent != kFaces) return kLeaf;
            RawMesh& m = mesh(at);
            std::uint64_t next;
            FaceGroup g;
            g.material = r_.cstring(at, end, next);
            std::uint64_t n = r_.u16(next);
            if (2 + n * 2 > end - next) r_.fail(next, "material face count " + std::to_string(n) + " exceeds its chunk");
            g.faces.resize(n);
            const std::uint64_t faceCount = m.faces.size() / 3;
            for (std::uint64_t i = 0; i < n; ++i) {
                g.faces[i] = r_.u16(next + 2 + 2 * i);
                if (g.faces[i] >= faceCount)
                    r_.fail(next + 2 + 2 * i, "material face index " + std::to_string(g.faces[i]) +
                                                  " out of range (" + std::to_string(faceCount) + " faces)");
            }
            m.groups.push_back(std::move(g));
            return kLeaf;
        }
        case kSmoothing: {
            if (parent != kFaces) return kLeaf;
            RawMesh& m = mesh(at);
            std::uint64_t n = m.faces.size() / 3;
            if (n * 4 > end - at) r_.fail(at, "smoothing groups need " + std::to_string(n * 4) + " bytes");
            m.smoothing.resize(n);
            for (std::uint64_t i = 0; i < n; ++i) m.smoothing[i] = r_.u32(at + 4 * i);
            return kLeaf;
        }
        case kCamera: {
            if (parent != kObject) return kLeaf;
            if (end - at < 32) r_.fail(at, "camera needs 32 bytes");
            Camera c;
            c.name = objectName_;
            c.position = vec3(at, "camera position");
            c.target = vec3(at + 12, "camera target");
            c.roll = r_.finite(at + 24, "camera roll");
            c.lensMm = r_.finite(at + 28, "camera lens");
            out_.cameras.push_back(c);
            return kLeaf;
        }
        case kLight: {
            if (parent != kObject) return kLeaf;
            if (end - at < 12) r_.fail(at, "light needs 12 bytes");
            Light l;
            l.name = objectName_;
            l.position = vec3(at, "light position");
            out_.lights.push_back(l);
            colour_ = &out_.lights.back().color;
            return at + 12;
        }
        case kMaterial:
            if (parent != kEditor) return kLeaf;
            materials_.emplace_back();
            return at;
        case kMatName: {
            if (parent != kMaterial) return kLeaf;
            std::uint64_t next;
            material(at).m.name = r_.cstring(at, end, next);
            return kLeaf;
        }
        case kAmbient: case kDiffuse: case kSpecular: {
            if (parent != kMaterial) return kLeaf;
            Material& m = material(at).m;
            colour_ = id == kAmbient ? &m.ambient : id == kDiffuse ? &m.diffuse : &m.specular;
            return at;
        }
        case kColorF: case kColorLinF:
            if (parent != kAmbient && parent != kDiffuse && parent != kSpecular && parent != kLight) return kLeaf;
            if (end - at < 12) r_.fail(at, "float colour needs 12 bytes");
            if (colour_) *colour_ = glm::clamp(vec3(at, "colour"), 0.0f, 1.0f);
            return kLeaf;
        case kColorB: case kColorLinB:
            if (parent != kAmbient && parent != kDiffuse && parent != kSpecular && parent != kLight) return kLeaf;
            if (end - at < 3) r_.fail(at, "byte colour needs 3 bytes");
            if (colour_) *colour_ = glm::vec3(r_.u8(at), r_.u8(at + 1), r_.u8(at + 2)) / 255.0f;
            return kLeaf;
        case kShininess: case kTransparency:
            if (parent != kMaterial) return kLeaf;
            percent_ = id == kShininess ? &material(at).m.shininess : &material(at).m.opacity;
            percentIsTransparency_ = id == kTransparency;
            return at;
        case kShinStrength:
            percent_ = nullptr;
            return parent == kMaterial ? at : kLeaf;
        case kPercentI: case kPercentF: {
            if (parent != kShininess && parent != kTransparency && parent != kShinStrength) return kLeaf;
            if (end - at < (id == kPercentI ? 2u : 4u)) r_.fail(at, "percentage truncated");
            float pct = id == kPercentI ? float(r_.i16(at)) : r_.finite(at, "percentage");
            pct = std::fmin(100.0f, std::fmax(0.0f, pct));
            // Shininess percent maps onto the Phong exponent range 0..128 that 3ds Max
            // uses; transparency is the complement of opacity.
            if (percent_) *percent_ = percentIsTransparency_ ? 1.0f - pct / 100.0f : pct * 1.28f;
            return kLeaf;
        }
        case kTwoSided:
            if (parent == kMaterial) material(at).m.twoSided = true;
            return kLeaf;
        case kTexMap: case kSpecMap: case kOpacMap: case kBumpMap: {
            if (parent != kMaterial) return kLeaf;
            TextureRole role = id == kTexMap ? TextureRole::Diffuse : id == kSpecMap ? TextureRole::Specular
                             : id == kOpacMap ? TextureRole::Opacity : TextureRole::Bump;
            mapName_ = &material(at).maps[int(role)];
            return at;
        }
        case kMapName: {
            if (parent != kTexMap && parent != kSpecMap && parent != kOpacMap && parent != kBumpMap) return kLeaf;
            std::uint64_t next;
            std::string n = r_.cstring(at, end, next);
            if (mapName_) *mapName_ = n;
            return kLeaf;
        }
        default:
            return kLeaf;  // unknown or unused (keyframer, viewports, ...): skipped by length
        }
    }

    int textureIndex(const std::string& name) {
        for (std::size_t i = 0; i < out_.textures.size(); ++i)
            if (out_.textures[i].name == name) return int(i);
        out_.textures.push_back({name, {}});
        return int(out_.textures.size() - 1);
    }

    // Face indices inside the mesh's vertex list; the first bad one fails with its offset.
    void checkFaces(const RawMesh& m) const {
        std::uint32_t highest = 0;
        for (std::uint32_t f : m.faces) highest = std::max(highest, f);
        if (highest < m.positions.size()) return;
        for (std::size_t i = 0; i < m.faces.size(); ++i)
            if (m.faces[i] >= m.positions.size())
                r_.fail(m.facesAt + 2 + 8 * (i / 3) + 2 * (i % 3),
                        "face index " + std::to_string(m.faces[i]) + " out of range (" +
                            std::to_string(m.positions.size()) + " vertices)");
    }

    // The material index of each of the mesh's face groups (-1: the default material).
    std::vector<int> groupMaterials(const RawMesh& m) const {
        std::vector<int> ids;
        for (const auto& g : m.groups) {
            int id = -1;
            for (std::size_t i = 0; i < out_.materials.size() && id < 0; ++i)
                if (out_.materials[i].name == g.material) id = int(i);
            if (id < 0 && !g.material.empty())
                logWarning(r_.name() + ": object '" + m.name + "' uses undefined material '" + g.material + "'");
            ids.push_back(id);
        }
        return ids;
    }

    void build() {
        for (auto& rm : materials_) {
            for (int k = 0; k < kTextureRoleCount; ++k)
                if (!rm.maps[k].empty()) rm.m.textures[k] = textureIndex(rm.maps[k]);
            out_.materials.push_back(rm.m);
        }
        // Everything that can fail or log happens here, serially and in mesh order, so
        // errors and warnings are those of a serial build whatever the threads do below.
        std::vector<std::vector<int>> materialOf(meshes_.size());
        for (std::size_t k = 0; k < meshes_.size(); ++k) {
            RawMesh& m = meshes_[k];
            const std::size_t nf = m.faces.size() / 3;
            if (nf == 0) continue;
            checkFaces(m);
            if (m.smoothing.size() != nf) m.smoothing.assign(nf, 0);
            materialOf[k] = groupMaterials(m);
        }
        // Meshes are independent: each builds its own vertices and index lists on any
        // thread, biggest first so that the last to finish is a small one.
        detail::ScratchLease<PartScratch> parts;
        if (parts->parts.size() < meshes_.size()) parts->parts.resize(meshes_.size());
        std::vector<std::size_t> order(meshes_.size());
        for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
            return meshes_[x].faces.size() > meshes_[y].faces.size();
        });
        parallelFor(order.size(), [&](std::size_t i) {
            const std::size_t k = order[i];
            buildMesh(meshes_[k], materialOf[k], parts->parts[k]);
        });
        // Then placed in mesh order: the model is the one a serial build makes.
        std::size_t total = 0;
        for (std::size_t k = 0; k < meshes_.size(); ++k) total += parts->parts[k].vertices.size();
        out_.vertices.reserve(total);
        for (std::size_t k = 0; k < meshes_.size(); ++k) {
            MeshPart& part = parts->parts[k];
            const std::uint32_t base = std::uint32_t(out_.vertices.size());
            out_.vertices.insert(out_.vertices.end(), part.vertices.begin(), part.vertices.end());
            for (Mesh& mesh : part.meshes) {
                for (std::uint32_t& i : mesh.indices) i += base;
                out_.meshes.push_back(std::move(mesh));
            }
            part.meshes.clear();
        }
    }
};

} // namespace

C3dsModel::C3dsModel(std::span<const std::byte> data, const std::string& name, const LoadOptions& options) {
    format = ModelFormat::ThreeDS;
    sourceName = name;
    Parser(data, name, options, *this).run();
}

} // namespace rtgi
