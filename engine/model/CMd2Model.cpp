#include "model/CMd2Model.h"

#include <cmath>

#include "model/LoadLimits.h"
#include "model/Md2Normals.h"
#include "model/detail/ByteReader.h"
#include "model/detail/FlatHash.h"

namespace rtgi {

namespace {

using detail::ByteReader;

// The largest coordinate a frame may decode to: far beyond any model, and small enough that
// differences, blends and squared lengths of positions stay finite in float.
constexpr float kMaxCoordinate = 1e18f;

struct Header {
    std::int32_t ident, version, skinWidth, skinHeight, frameSize, numSkins, numXyz, numSt,
        numTris, numGlCmds, numFrames, ofsSkins, ofsSt, ofsTris, ofsFrames, ofsGlCmds, ofsEnd;
};


void checkCount(const ByteReader& r, std::uint64_t at, std::int32_t v, std::int32_t max, const char* what) {
    if (v < 0 || v > max)
        r.fail(at, std::string(what) + " " + std::to_string(v) + " outside 0.." + std::to_string(max));
}

void checkSection(const ByteReader& r, std::uint64_t at, std::int32_t ofs, std::int64_t count,
                  std::int64_t size, const char* what) {
    if (ofs < 68 && count > 0) r.fail(at, std::string(what) + " offset " + std::to_string(ofs) + " inside the header");
    std::uint64_t end = std::uint64_t(std::int64_t(ofs)) + std::uint64_t(count) * std::uint64_t(size);
    if (ofs < 0 || end > r.size())
        r.fail(at, std::string(what) + " (offset " + std::to_string(ofs) + ", " + std::to_string(count) +
                       " x " + std::to_string(size) + " bytes) runs past the end of the file (" +
                       std::to_string(r.size()) + " bytes)");
}

} // namespace

std::string md2AnimationName(const std::string& frameName) {
    std::size_t n = frameName.size();
    while (n > 0 && frameName[n - 1] >= '0' && frameName[n - 1] <= '9') --n;
    // Some exporters write "run_1"; the separator is not part of the name.
    while (n > 0 && (frameName[n - 1] == '_' || frameName[n - 1] == '-')) --n;
    return n ? frameName.substr(0, n) : frameName;
}

CMd2Model::CMd2Model(std::span<const std::byte> data, const std::string& name, const LoadOptions& options) {
    format = ModelFormat::Md2;
    sourceName = name;
    ByteReader r(data, name);
    if (r.size() < 68) r.fail(0, "file too short for an MD2 header (68 bytes)");
    Header h;
    std::int32_t* f = &h.ident;
    for (int i = 0; i < 17; ++i) f[i] = r.i32(4 * std::uint64_t(i));
    if (h.ident != 0x32504449) r.fail(0, "not an MD2 file (ident is not IDP2)");
    if (h.version != 8) r.fail(4, "MD2 version " + std::to_string(h.version) + ", expected 8");
    checkCount(r, 20, h.numSkins, limits::kMd2MaxSkins, "skin count");
    checkCount(r, 24, h.numXyz, limits::kMd2MaxVertices, "vertex count");
    checkCount(r, 28, h.numSt, limits::kMd2MaxTexcoords, "texture coordinate count");
    checkCount(r, 32, h.numTris, limits::kMd2MaxTriangles, "triangle count");
    checkCount(r, 36, h.numGlCmds, limits::kMd2MaxGlCommands, "GL command count");
    checkCount(r, 40, h.numFrames, limits::kMd2MaxFrames, "frame count");
    if (h.numFrames < 1) r.fail(40, "an MD2 model needs at least one frame");
    if (h.numXyz < 1) r.fail(24, "an MD2 model needs at least one vertex");
    if (h.numTris > 0 && h.numSt < 1) r.fail(28, "triangles without texture coordinates");
    if (h.skinWidth <= 0 || h.skinHeight <= 0)
        r.fail(8, "skin size " + std::to_string(h.skinWidth) + "x" + std::to_string(h.skinHeight) + " is not positive");
    if (std::int64_t(h.frameSize) < 40 + 4 * std::int64_t(h.numXyz))
        r.fail(16, "frame size " + std::to_string(h.frameSize) + " below 40 + 4 * " + std::to_string(h.numXyz));
    checkSection(r, 44, h.ofsSkins, h.numSkins, 64, "skins");
    checkSection(r, 48, h.ofsSt, h.numSt, 4, "texture coordinates");
    checkSection(r, 52, h.ofsTris, h.numTris, 12, "triangles");
    checkSection(r, 56, h.ofsFrames, h.numFrames, h.frameSize, "frames");
    checkSection(r, 60, h.ofsGlCmds, h.numGlCmds, 4, "GL commands");
    if (h.ofsEnd < 0 || std::uint64_t(h.ofsEnd) > r.size())
        r.fail(64, "end offset " + std::to_string(h.ofsEnd) + " past the end of the file");

    // Skins: names may fill all 64 bytes without a NUL.
    for (std::int32_t i = 0; i < h.numSkins; ++i) {
        std::string skin = r.fixedString(std::uint64_t(h.ofsSkins) + 64 * std::uint64_t(i), 64);
        if (!skin.empty()) textures.push_back({skin, {}});
    }
    Material mat;
    mat.name = "skin";
    mat.ambient = glm::vec3(1.0f);
    mat.diffuse = glm::vec3(1.0f);
    if (!textures.empty()) mat.textures[int(TextureRole::Diffuse)] = 0;
    materials.push_back(mat);

    // GL commands are not used for drawing (the triangle list is enough) but a file whose
    // commands are broken is broken; check them so the error is reported here.
    {
        std::uint64_t at = std::uint64_t(h.ofsGlCmds), end = at + 4 * std::uint64_t(h.numGlCmds);
        while (at < end) {
            std::int32_t n = r.i32(at);
            at += 4;
            if (n == 0) break;
            std::uint64_t k = n < 0 ? std::uint64_t(-std::int64_t(n)) : std::uint64_t(n);
            if (k * 12 > end - at) r.fail(at - 4, "GL command of " + std::to_string(k) + " vertices runs past its section");
            for (std::uint64_t i = 0; i < k; ++i) {
                std::int32_t idx = r.i32(at + 12 * i + 8);
                if (idx < 0 || idx >= h.numXyz) r.fail(at + 12 * i + 8, "GL command vertex index " + std::to_string(idx) + " out of range");
            }
            at += 12 * k;
        }
    }

    // Frames, kept compressed; animations from their names.
    Md2Frames kf;
    kf.sourceVertexCount = std::uint32_t(h.numXyz);
    kf.frames.resize(std::size_t(h.numFrames));
    for (std::int32_t i = 0; i < h.numFrames; ++i) {
        options.checkCancel(name);
        std::uint64_t at = std::uint64_t(h.ofsFrames) + std::uint64_t(h.frameSize) * std::uint64_t(i);
        Md2Frame& fr = kf.frames[std::size_t(i)];
        for (int k = 0; k < 3; ++k) fr.scale[k] = r.finite(at + 4 * std::uint64_t(k), "frame scale");
        for (int k = 0; k < 3; ++k) fr.translate[k] = r.finite(at + 12 + 4 * std::uint64_t(k), "frame translate");
        for (int k = 0; k < 3; ++k) {
            // Bytes 0..255 decode to translate .. translate + 255 scale; both ends in range
            // keep every frame's positions, and their blends, finite.
            const float far = fr.translate[k] + 255.0f * fr.scale[k];
            if (!(std::fabs(fr.translate[k]) <= kMaxCoordinate && std::fabs(far) <= kMaxCoordinate))
                r.fail(at + 4 * std::uint64_t(k), "frame scale and translate reach coordinate " +
                                                      std::to_string(std::fabs(far) > std::fabs(fr.translate[k]) ? far : fr.translate[k]) +
                                                      ", beyond +-1e18");
        }
        fr.name = r.fixedString(at + 24, 16);
        r.need(at + 40, 4 * std::uint64_t(h.numXyz), "frame vertices");
        const auto* p = reinterpret_cast<const std::uint8_t*>(r.ptr(at + 40));
        fr.packed.assign(p, p + 4 * std::size_t(h.numXyz));
        for (std::int32_t v = 0; v < h.numXyz; ++v)
            if (fr.packed[4 * std::size_t(v) + 3] >= kMd2NormalCount)
                r.fail(at + 40 + 4 * std::uint64_t(v) + 3,
                       "normal index " + std::to_string(fr.packed[4 * std::size_t(v) + 3]) + " is not below 162");
        std::string anim = md2AnimationName(fr.name);
        if (animations.empty() || animations.back().name != anim) animations.push_back({anim, i, 0});
        ++animations.back().count;
        options.report(0.8f * float(i + 1) / float(h.numFrames));
    }

    // Triangles: a vertex per (xyz, st) pair, since MD2 indexes them separately.
    Mesh mesh;
    mesh.name = "md2";
    mesh.material = 0;
    mesh.indices.reserve(3 * std::size_t(h.numTris));
    detail::FlatHash96 map(3 * std::size_t(h.numTris));
    std::vector<std::uint32_t> st;
    for (std::int32_t t = 0; t < h.numTris; ++t) {
        std::uint64_t at = std::uint64_t(h.ofsTris) + 12 * std::uint64_t(t);
        std::uint32_t c[3];
        // MD2 winds clockwise; emit 0, 2, 1 for counter-clockwise front faces.
        const int order[3] = {0, 2, 1};
        for (int k = 0; k < 3; ++k) {
            int o = order[k];
            std::uint16_t xi = r.u16(at + 2 * std::uint64_t(o));
            std::uint16_t si = r.u16(at + 6 + 2 * std::uint64_t(o));
            if (xi >= h.numXyz) r.fail(at + 2 * std::uint64_t(o), "triangle vertex index " + std::to_string(xi) + " out of range");
            if (si >= h.numSt) r.fail(at + 6 + 2 * std::uint64_t(o), "triangle texture index " + std::to_string(si) + " out of range");
            std::uint32_t id = std::uint32_t(kf.sourceVertex.size());
            std::uint32_t got = map.findOrInsert({xi, si, 0}, id);
            if (got == id) {
                kf.sourceVertex.push_back(xi);
                st.push_back(si);
            }
            c[k] = got;
        }
        mesh.indices.insert(mesh.indices.end(), {c[0], c[1], c[2]});
    }
    meshes.push_back(std::move(mesh));
    vertices.resize(kf.sourceVertex.size());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        std::uint64_t at = std::uint64_t(h.ofsSt) + 4 * std::uint64_t(st[i]);
        vertices[i].uv = {float(r.i16(at)) / float(h.skinWidth), float(r.i16(at + 2)) / float(h.skinHeight)};
    }
    keyframes = std::move(kf);
    std::vector<glm::vec3> p, n;
    interpolateMd2(*keyframes, 0, 0, 0.0f, p, n);
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        vertices[i].position = p[i];
        vertices[i].normal = n[i];
    }
    options.report(1.0f);
}

void interpolateMd2(const Md2Frames& frames, std::size_t a, std::size_t b, float t,
                    std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals) {
    if (a >= frames.frames.size() || b >= frames.frames.size())
        throw Error("MD2 frame " + std::to_string(std::max(a, b)) + " out of range (" +
                    std::to_string(frames.frames.size()) + " frames)");
    const Md2Frame& fa = frames.frames[a];
    const Md2Frame& fb = frames.frames[b];
    const auto& table = md2Normals();
    positions.resize(frames.sourceVertex.size());
    normals.resize(frames.sourceVertex.size());
    for (std::size_t i = 0; i < frames.sourceVertex.size(); ++i) {
        std::size_t s = 4 * std::size_t(frames.sourceVertex[i]);
        glm::vec3 qa(fa.packed[s], fa.packed[s + 1], fa.packed[s + 2]);
        glm::vec3 qb(fb.packed[s], fb.packed[s + 1], fb.packed[s + 2]);
        glm::vec3 pa = qa * fa.scale + fa.translate, pb = qb * fb.scale + fb.translate;
        positions[i] = pa + (pb - pa) * t;
        glm::vec3 n = table[fa.packed[s + 3] % kMd2NormalCount] * (1.0f - t) +
                      table[fb.packed[s + 3] % kMd2NormalCount] * t;
        float len = glm::length(n);
        // Opposite normals blended half-way cancel; keep frame a's then.
        normals[i] = len > 1e-6f ? n / len : table[fa.packed[s + 3] % kMd2NormalCount];
    }
}

} // namespace rtgi
