// PLY, OFF and STL straight from the C3DModel arrays (no halfedge mesh, no ostream per
// value): Sponza OBJ -> PLY spent most of its writing time building OpenMesh's TriMesh
// and in its PLY writer's per-value stream output. Kept over the libraries because it
// wins: rtgi-bench --benchmark_filter=Convert (benchmarks/bench_convert.cpp) runs
// rtgi-convert and `assimp export` on the same input; Sponza OBJ -> PLY took 99 ms of CPU
// against assimp's 437 ms (x_assimp_cpu 4.4). Replace it if that ratio falls below 1.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <optional>
#include <cmath>
#include <limits>

#include "core/Error.h"
#include "model/export/ModelExport.h"
#include "model/export/RawWriter.h"

namespace rtgi {
namespace {

// Only the position, normal and uv prefix of Vertex is written; binary PLY with uv copies
// whole vertices, so its layout must be the one the header announces.
static_assert(offsetof(Vertex, position) == 0 && offsetof(Vertex, normal) == 12 && offsetof(Vertex, uv) == 24);

std::string oneWord(std::string s) {
    for (auto& c : s)
        if (static_cast<unsigned char>(c) <= ' ') c = '_';
    return s.empty() ? std::string("rtgi") : s;
}
std::string oneLine(std::string s) {
    for (auto& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

// The faces as written: every mesh's triangles in order. A triangle with a repeated
// corner (i0 == i1, ...) is written on copies of its vertices appended after the model's
// own, as the OpenMesh path did: OpenMesh's readers drop a face with a repeated vertex,
// and no triangle may be lost on the way.
struct Layout {
    std::size_t triangles = 0;
    std::vector<std::uint32_t> extra;  // source vertex of each appended vertex
    bool anyUv = false;
};

Layout layoutOf(const C3DModel& m, bool indexed) {
    Layout l;
    for (const auto& v : m.vertices)
        if (v.uv != glm::vec2(0.0f)) { l.anyUv = true; break; }
    for (const auto& me : m.meshes) {
        const std::size_t n = me.indices.size() / 3;
        l.triangles += n;
        if (!indexed) continue;
        for (std::size_t t = 0; t < n; ++t) {
            const std::uint32_t* i = &me.indices[3 * t];
            if (i[0] == i[1] || i[1] == i[2] || i[0] == i[2]) l.extra.insert(l.extra.end(), i, i + 3);
        }
    }
    return l;
}

// Calls f(a, b, c) with the written vertex indices of every triangle, in order.
template <class F>
void forEachTriangle(const C3DModel& m, F&& f) {
    std::uint64_t next = m.vertices.size();
    for (const auto& me : m.meshes) {
        const std::size_t n = me.indices.size() / 3;
        for (std::size_t t = 0; t < n; ++t) {
            const std::uint32_t* i = &me.indices[3 * t];
            if (i[0] == i[1] || i[1] == i[2] || i[0] == i[2]) {
                f(next, next + 1, next + 2);
                next += 3;
            } else {
                f(i[0], i[1], i[2]);
            }
        }
    }
}

class Progress {
public:
    Progress(std::atomic<float>* p, double total) : p_(p), total_(std::max(1.0, total)) {}
    void add(double n) {
        done_ += n;
        if (p_) p_->store(float(std::min(1.0, done_ / total_)), std::memory_order_relaxed);
    }

private:
    std::atomic<float>* p_;
    double total_, done_ = 0;
};

constexpr std::size_t kStep = 4096;  // records per reserved Tail

// Vertices (the model's, then the copies) in blocks of kStep: f(d, vertex) -> d.
template <class F>
void writeVertices(RawWriter& w, const C3DModel& m, const Layout& l, std::size_t most, Progress& pr, F&& f) {
    std::string& s = w.buf();
    const std::size_t nv = m.vertices.size(), total = nv + l.extra.size();
    for (std::size_t i0 = 0; i0 < total; i0 += kStep) {
        const std::size_t i1 = std::min(total, i0 + kStep);
        Tail tail(s, (i1 - i0) * most);
        char* d = tail.begin();
        for (std::size_t i = i0; i < i1; ++i) d = f(d, m.vertices[i < nv ? i : l.extra[i - nv]]);
        tail.end(d);
        w.maybeFlush();
        pr.add(double(i1 - i0));
    }
}

// Triangles in blocks of kStep: f(d, a, b, c) -> d.
template <class F>
void writeFaces(RawWriter& w, const C3DModel& m, std::size_t most, Progress& pr, F&& f) {
    std::string& s = w.buf();
    std::optional<Tail> tail;
    char* d = nullptr;
    std::size_t inBlock = 0;
    forEachTriangle(m, [&](std::uint64_t a, std::uint64_t b, std::uint64_t c) {
        if (!tail) {
            tail.emplace(s, kStep * most);
            d = tail->begin();
        }
        d = f(d, a, b, c);
        if (++inBlock == kStep) {
            tail->end(d);
            tail.reset();
            inBlock = 0;
            w.maybeFlush();
            pr.add(double(kStep));
        }
    });
    if (tail) {
        tail->end(d);
        pr.add(double(inBlock));
    }
}

// The text vertex line PLY and OFF share: "x y z nx ny nz[ s t]\n".
char* textVertexLine(char* d, const Vertex& v, bool uv) {
    d = floatAt(d, v.position.x); *d++ = ' '; d = floatAt(d, v.position.y); *d++ = ' '; d = floatAt(d, v.position.z);
    *d++ = ' '; d = floatAt(d, v.normal.x); *d++ = ' '; d = floatAt(d, v.normal.y); *d++ = ' '; d = floatAt(d, v.normal.z);
    if (uv) { *d++ = ' '; d = floatAt(d, v.uv.x); *d++ = ' '; d = floatAt(d, v.uv.y); }
    *d++ = '\n';
    return d;
}

// The text face line of a triangle, PLY's and OFF's: "3 a b c\n".
char* textTriangleLine(char* d, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
    *d++ = '3';
    *d++ = ' '; d = uintAt(d, a); *d++ = ' '; d = uintAt(d, b); *d++ = ' '; d = uintAt(d, c);
    *d++ = '\n';
    return d;
}

void writePly(const C3DModel& m, bool binary, const std::filesystem::path& path, std::atomic<float>* progress) {
    const Layout l = layoutOf(m, true);
    const std::uint64_t nv = m.vertices.size() + l.extra.size();
    if (nv > std::uint64_t(std::numeric_limits<std::int32_t>::max()))
        throw Error(path.string(), "PLY: " + std::to_string(nv) + " vertices do not fit the int vertex indices");
    RawWriter w(path);
    std::string& s = w.buf();
    s += "ply\nformat ";
    s += binary ? "binary_little_endian" : "ascii";
    s += " 1.0\ncomment written by rtgi-convert from ";
    s += oneLine(m.sourceName);
    s += "\nelement vertex ";
    putUint(s, nv);
    s += "\nproperty float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\n";
    if (l.anyUv) s += "property float s\nproperty float t\n";
    s += "element face ";
    putUint(s, l.triangles);
    s += "\nproperty list uchar int vertex_indices\nend_header\n";
    Progress pr(progress, double(nv + l.triangles));
    if (binary && l.anyUv && std::endian::native == std::endian::little) {
        // x y z nx ny nz s t float: Vertex's own layout, so the array goes out as it is.
        w.writeDirect(m.vertices.data(), m.vertices.size() * sizeof(Vertex));
        pr.add(double(m.vertices.size()));
        for (std::uint32_t src : l.extra) {
            w.buf().append(reinterpret_cast<const char*>(&m.vertices[src]), sizeof(Vertex));
            pr.add(1.0);
        }
    }
    if (binary) {
        const std::size_t floats = l.anyUv ? 8 : 6;
        if (!(l.anyUv && std::endian::native == std::endian::little)) writeVertices(w, m, l, 4 * floats, pr, [&](char* d, const Vertex& v) {
            if constexpr (std::endian::native == std::endian::little) {
                std::memcpy(d, &v, 4 * floats);  // x y z nx ny nz [s t]: Vertex's own layout
                return d + 4 * floats;
            } else {
                const float* f = &v.position.x;
                for (std::size_t k = 0; k < floats; ++k) d = putLE(d, f[k]);
                return d;
            }
        });
        writeFaces(w, m, 13, pr, [](char* d, std::uint64_t a, std::uint64_t b, std::uint64_t c) {
            *d++ = 3;
            d = putLE(d, std::int32_t(a));
            d = putLE(d, std::int32_t(b));
            return putLE(d, std::int32_t(c));
        });
    } else {
        writeVertices(w, m, l, 8 * 17, pr, [&](char* d, const Vertex& v) { return textVertexLine(d, v, l.anyUv); });
        writeFaces(w, m, 2 + 3 * 11 + 1, pr, textTriangleLine);
    }
    w.close();
}

// Geomview OFF, text: "[ST]NOFF", vertex lines "x y z nx ny nz [s t]", faces "3 a b c".
void writeOff(const C3DModel& m, const std::filesystem::path& path, std::atomic<float>* progress) {
    const Layout l = layoutOf(m, true);
    const std::uint64_t nv = m.vertices.size() + l.extra.size();
    RawWriter w(path);
    std::string& s = w.buf();
    s += l.anyUv ? "STNOFF\n" : "NOFF\n";  // no comment line: not every OFF reader skips one
    putUint(s, nv);
    s += ' ';
    putUint(s, l.triangles);
    s += " 0\n";
    Progress pr(progress, double(nv + l.triangles));
    writeVertices(w, m, l, 8 * 17, pr, [&](char* d, const Vertex& v) { return textVertexLine(d, v, l.anyUv); });
    writeFaces(w, m, 2 + 3 * 21 + 1, pr, textTriangleLine);
    w.close();
}

// Unit facet normal in winding order; zero for a degenerate triangle.
glm::vec3 facetNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    const glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    return len > 0.0f && std::isfinite(len) ? n / len : glm::vec3(0.0f);
}

// STL: binary (80-byte header that never starts with "solid", count, 50 bytes a facet)
// or text. One normal per facet, from the corners.
void writeStl(const C3DModel& m, bool binary, const std::filesystem::path& path, std::atomic<float>* progress) {
    const Layout l = layoutOf(m, false);
    if (binary && l.triangles > std::numeric_limits<std::uint32_t>::max())
        throw Error(path.string(), "binary STL: " + std::to_string(l.triangles) + " triangles exceed its 32-bit count");
    RawWriter w(path);
    std::string& s = w.buf();
    Progress pr(progress, double(l.triangles));
    const std::string name = oneWord(path.stem().string());
    if (binary) {
        std::string header = "binary STL written by rtgi-convert from " + oneLine(m.sourceName);
        header.resize(80, '\0');
        s += header;
        char count[4];
        putLE(count, std::uint32_t(l.triangles));
        s.append(count, 4);
    } else {
        s += "solid " + name + "\n";
    }
    for (const auto& me : m.meshes) {
        const std::size_t nt = me.indices.size() / 3;
        for (std::size_t t0 = 0; t0 < nt; t0 += kStep) {
            const std::size_t t1 = std::min(nt, t0 + kStep);
            Tail tail(s, (t1 - t0) * (binary ? 50 : 4 * 3 * 17 + 128));
            char* d = tail.begin();
            for (std::size_t t = t0; t < t1; ++t) {
                const glm::vec3& a = m.vertices[me.indices[3 * t]].position;
                const glm::vec3& b = m.vertices[me.indices[3 * t + 1]].position;
                const glm::vec3& c = m.vertices[me.indices[3 * t + 2]].position;
                const glm::vec3 n = facetNormal(a, b, c);
                if (binary) {
                    for (const glm::vec3* p : {&n, &a, &b, &c})
                        for (int k = 0; k < 3; ++k) d = putLE(d, (*p)[k]);
                    d = putLE(d, std::uint16_t(0));
                } else {
                    auto line = [&d](const char* key, std::size_t len, const glm::vec3& v) {
                        std::memcpy(d, key, len);
                        d += len;
                        d = floatAt(d, v.x); *d++ = ' '; d = floatAt(d, v.y); *d++ = ' '; d = floatAt(d, v.z); *d++ = '\n';
                    };
                    line("facet normal ", 13, n);
                    std::memcpy(d, "  outer loop\n", 13);
                    d += 13;
                    line("    vertex ", 11, a);
                    line("    vertex ", 11, b);
                    line("    vertex ", 11, c);
                    std::memcpy(d, "  endloop\nendfacet\n", 19);
                    d += 19;
                }
            }
            tail.end(d);
            w.maybeFlush();
            pr.add(double(t1 - t0));
        }
    }
    if (!binary) s += "endsolid " + name + "\n";
    w.close();
}

void writeOm(const C3DModel& m, bool, const std::filesystem::path& path, std::atomic<float>*) {
    writeOpenMesh(m, ModelFormat::Om, true, path);
}
void writeOffText(const C3DModel& m, bool, const std::filesystem::path& path, std::atomic<float>* progress) {
    writeOff(m, path, progress);
}

// One row per format writeMeshFile writes (3DS and MD2 are read only; OBJ is writeObj,
// as it comes with its MTL).
using MeshWriter = void (*)(const C3DModel&, bool binary, const std::filesystem::path&, std::atomic<float>*);
struct MeshWriterRow {
    ModelFormat format;
    MeshWriter write;
};
constexpr MeshWriterRow kMeshWriters[] = {
    {ModelFormat::Off, &writeOffText},
    {ModelFormat::Ply, &writePly},
    {ModelFormat::Stl, &writeStl},
    {ModelFormat::Om, &writeOm},
};

MeshWriter writerOf(ModelFormat f) {
    for (const auto& r : kMeshWriters)
        if (r.format == f) return r.write;
    return nullptr;
}

} // namespace

bool writes(ModelFormat f) {
    return f == ModelFormat::Obj || writerOf(f) != nullptr;
}

void writeMeshFile(const C3DModel& m, ModelFormat format, bool binary, const std::filesystem::path& path,
                   std::atomic<float>* progress) {
    const MeshWriter write = writerOf(format);
    if (!write) throw Error(path.string(), std::string("writeMeshFile cannot write ") + toString(format));
    write(m, binary, path, progress);
    if (progress) progress->store(1.0f, std::memory_order_relaxed);
}

} // namespace rtgi
