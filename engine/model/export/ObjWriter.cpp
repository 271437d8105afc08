// OBJ + MTL writer.
//
// Our own writer, kept because it wins: rtgi-bench --benchmark_filter=Convert
// (benchmarks/bench_convert.cpp) runs rtgi-convert and `assimp export` on the same input;
// Sibenik 3DS -> OBJ took 156 ms of CPU against assimp's 688 ms (x_assimp_cpu 4.4).
// Replace it if that ratio falls below 1.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <map>
#include <thread>

#include "core/Error.h"
#include "model/export/ModelExport.h"
#include "model/export/RawWriter.h"

namespace rtgi {
namespace {

// Names go on one line: line breaks would start a new statement.
std::string oneLine(const std::string& s) {
    std::string o = s;
    for (auto& c : o) if (c == '\n' || c == '\r') c = ' ';
    return o;
}

} // namespace

bool slowWriteRequested() {
    const char* e = std::getenv("RTGI_CONVERT_SLOW_WRITE");
    return e && *e && std::strcmp(e, "0") != 0;
}

ObjTextures planObjTextures(const C3DModel& m, const std::filesystem::path& outputDir, bool copyTextures) {
    namespace fs = std::filesystem;
    ObjTextures t;
    std::error_code ec;
    const fs::path dir = fs::weakly_canonical(fs::absolute(outputDir.empty() ? fs::path(".") : outputDir), ec);
    std::map<std::string, fs::path> taken;  // file name in outputDir -> source
    for (const auto& ref : m.textures) {
        if (!ref.found()) {
            t.reference.push_back(ref.name);
            t.notFound.push_back(ref.name);
            continue;
        }
        const fs::path src = fs::weakly_canonical(fs::absolute(ref.path), ec);
        if (copyTextures) {
            const std::string stem = src.stem().string(), ext = src.extension().string();
            std::string name = src.filename().string();
            for (int k = 2;; ++k) {
                auto it = taken.find(name);
                if (it == taken.end() || it->second == src) break;
                name = stem + "_" + std::to_string(k) + ext;
            }
            if (!taken.count(name)) t.copies.push_back({src, dir / name});
            taken[name] = src;
            t.reference.push_back(name);
        } else {
            fs::path rel = src.lexically_relative(dir);
            t.reference.push_back(rel.empty() ? src.generic_string() : rel.generic_string());
        }
    }
    return t;
}

void writeMtl(const C3DModel& m, const ObjTextures& textures, const std::filesystem::path& path) {
    RawWriter w(path);
    std::string& s = w.buf();
    s += "# written by rtgi-convert from ";
    s += oneLine(m.sourceName);
    s += "\n";
    static const char* kMapKey[kTextureRoleCount] = {"map_Kd", "map_Ka", "map_Ks", "map_bump", "map_d"};
    auto colour = [&s](const char* key, const glm::vec3& c) {
        s += key;
        for (int i = 0; i < 3; ++i) { s += ' '; putFloat(s, c[i]); }
        s += '\n';
    };
    for (std::size_t i = 0; i < m.materials.size(); ++i) {
        const Material& mat = m.materials[i];
        s += "\nnewmtl ";
        s += mat.name.empty() ? "material_" + std::to_string(i) : oneLine(mat.name);
        s += '\n';
        colour("Ka", mat.ambient);
        colour("Kd", mat.diffuse);
        colour("Ks", mat.specular);
        s += "Ns "; putFloat(s, mat.shininess); s += '\n';
        s += "d "; putFloat(s, mat.opacity); s += '\n';
        s += "illum "; putUint(s, std::uint64_t(mat.illum < 0 ? 0 : mat.illum)); s += '\n';
        for (int r = 0; r < kTextureRoleCount; ++r) {
            const int ti = mat.textures[r];
            if (ti < 0 || std::size_t(ti) >= textures.reference.size()) continue;
            s += kMapKey[r];
            s += ' ';
            s += oneLine(textures.reference[std::size_t(ti)]);
            s += '\n';
        }
        w.maybeFlush();
    }
    w.close();
}

void writeObj(const C3DModel& m, const std::string& mtlName, const std::filesystem::path& path,
              std::atomic<float>* progress) {
    RawWriter w(path);
    std::string& s = w.buf();
    bool anyUv = false;
    for (const auto& v : m.vertices) if (v.uv != glm::vec2(0.0f)) { anyUv = true; break; }
    std::size_t triangles = 0;
    for (const auto& mesh : m.meshes) triangles += mesh.triangleCount();
    const double total = double(m.vertices.size()) + double(triangles) + 1.0;
    double done = 0.0;
    auto report = [&](double more) {
        done += more;
        if (progress) progress->store(float(done / total), std::memory_order_relaxed);
    };
    s += "# written by rtgi-convert from ";
    s += oneLine(m.sourceName);
    s += "\n# ";
    putUint(s, m.vertices.size());
    s += " vertices, ";
    putUint(s, triangles);
    s += " triangles\n";
    if (!mtlName.empty()) { s += "mtllib "; s += mtlName; s += '\n'; }
    // Lines go out in blocks: each block reserves its worst case (maxLine bytes a line),
    // is written in place, flushed, and reported as `weight` of the work a line.
    constexpr std::size_t kBlock = 4096;
    auto writeLines = [&](std::size_t count, std::size_t maxLine, double weight, auto line) {
        for (std::size_t i0 = 0; i0 < count; i0 += kBlock) {
            const std::size_t i1 = std::min(count, i0 + kBlock);
            Tail tail(s, (i1 - i0) * maxLine);
            char* d = tail.begin();
            for (std::size_t i = i0; i < i1; ++i) d = line(d, i);
            tail.end(d);
            w.maybeFlush();
            report(double(i1 - i0) * weight);
        }
    };
    // One pass per attribute: all v, then all vt, then all vn (readers expect them before
    // the faces; the order of kinds among themselves is free).
    const std::size_t nv = m.vertices.size();
    writeLines(nv, 112, 1.0 / 3.0, [&](char* d, std::size_t i) {
        const glm::vec3& p = m.vertices[i].position;
        *d++ = 'v'; *d++ = ' '; d = floatAt(d, p.x); *d++ = ' '; d = floatAt(d, p.y); *d++ = ' '; d = floatAt(d, p.z); *d++ = '\n';
        return d;
    });
    if (anyUv)
        writeLines(nv, 80, 1.0 / 3.0, [&](char* d, std::size_t i) {
            const glm::vec2& t = m.vertices[i].uv;
            *d++ = 'v'; *d++ = 't'; *d++ = ' '; d = floatAt(d, t.x); *d++ = ' '; d = floatAt(d, t.y); *d++ = '\n';
            return d;
        });
    writeLines(nv, 112, anyUv ? 1.0 / 3.0 : 1.0 / 1.5, [&](char* d, std::size_t i) {
        const glm::vec3& n = m.vertices[i].normal;
        *d++ = 'v'; *d++ = 'n'; *d++ = ' '; d = floatAt(d, n.x); *d++ = ' '; d = floatAt(d, n.y); *d++ = ' '; d = floatAt(d, n.z); *d++ = '\n';
        return d;
    });
    // Meshes without a material first: OBJ has no statement that ends a usemtl.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < m.meshes.size(); ++i) if (m.meshes[i].material < 0) order.push_back(i);
    for (std::size_t i = 0; i < m.meshes.size(); ++i) if (m.meshes[i].material >= 0) order.push_back(i);
    for (std::size_t mi : order) {
        const Mesh& mesh = m.meshes[mi];
        if (mesh.indices.empty()) continue;
        s += "o ";
        s += mesh.name.empty() ? "mesh_" + std::to_string(mi) : oneLine(mesh.name);
        s += '\n';
        if (mesh.material >= 0) {
            const Material& mat = m.materials[std::size_t(mesh.material)];
            s += "usemtl ";
            s += mat.name.empty() ? "material_" + std::to_string(mesh.material) : oneLine(mat.name);
            s += '\n';
        }
        writeLines(mesh.indices.size() / 3, 112, 1.0, [&](char* d, std::size_t t) {
            *d++ = 'f';
            for (int k = 0; k < 3; ++k) {
                // index + 1 is at most 2^32: 10 digits, three times, plus 4 separators.
                const std::uint64_t i = std::uint64_t(mesh.indices[3 * t + std::size_t(k)]) + 1;
                *d++ = ' ';
                char* first = d;
                d = uintAt(d, i);
                const std::size_t len = std::size_t(d - first);
                *d++ = '/';
                if (anyUv) { std::memcpy(d, first, len); d += len; }
                *d++ = '/';
                std::memcpy(d, first, len);
                d += len;
            }
            *d++ = '\n';
            return d;
        });
    }
    w.close();
    if (progress) progress->store(1.0f, std::memory_order_relaxed);
}

} // namespace rtgi
