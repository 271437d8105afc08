#include "model/OpenMeshReader.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/Error.h"
#include "model/ModelFormat.h"
#include "model/Normals.h"
#include "model/detail/OpenMeshErrors.h"

namespace rtgi {
namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;
using detail::CaptureOpenMeshErrors;
namespace fs = std::filesystem;

// The first bytes of the file, enough for any header we check.
std::string head(const fs::path& path, std::size_t n) {
    std::ifstream f(path, std::ios::binary);
    std::string s(n, '\0');
    f.read(s.data(), std::streamsize(n));
    s.resize(std::size_t(f.gcount()));
    return s;
}

// Whitespace-separated tokens of a text header, # comments skipped.
std::vector<std::string> tokens(const std::string& text, std::size_t max) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (i < text.size() && out.size() < max) {
        char c = text[i];
        if (c == '#') { while (i < text.size() && text[i] != '\n') ++i; continue; }
        if (std::isspace(static_cast<unsigned char>(c))) { ++i; continue; }
        std::size_t j = i;
        while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j])) && text[j] != '#') ++j;
        out.push_back(text.substr(i, j - i));
        i = j;
    }
    return out;
}

bool toCount(const std::string& s, std::uint64_t& v) {
    if (s.empty() || s.size() > 19) return false;
    v = 0;
    for (char c : s) {
        if (c < '0' || c > '9') return false;
        v = v * 10 + std::uint64_t(c - '0');
    }
    return true;
}

// The size of a PLY scalar type in a binary file; 1 for a name we do not know, so an
// unknown type never makes a file look too short.
std::uint64_t plyTypeBytes(const std::string& type) {
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" || type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 1;
}

std::uint32_t le32(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(s[at + std::size_t(i)]);
    return v;
}

// OpenMesh's readers reserve what a header announces; a count the file cannot hold is an
// allocation bomb (assimp's invalid/OutOfMemory.off announces 3.5e12 vertices).
void checkHeader(const fs::path& path, ModelFormat format, std::uint64_t size) {
    const std::string name = path.string();
    if (size == 0) throw Error(where(name, 0), "empty file");
    const std::string h = head(path, 1 << 16);
    auto fits = [&](std::uint64_t count, std::uint64_t minBytes, const std::string& what, std::uint64_t at) {
        if (count > size / minBytes)
            throw Error(where(name, at), what + " count " + std::to_string(count) + " cannot fit in a file of " +
                                             std::to_string(size) + " bytes");
    };
    if (format == ModelFormat::Off) {
        auto t = tokens(h, 5);
        if (t.empty() || t[0].find("OFF") == std::string::npos)
            throw Error(where(name, 0), "not an OFF file (no OFF keyword)");
        std::size_t k = 1;
        if (k < t.size() && t[k] == "BINARY") {
            // The counts follow the header line as int32s in the machine's byte order (as
            // OpenMesh reads them); it reserves them before reading a vertex.
            const std::size_t eol = h.find('\n', h.find("BINARY"));
            if (eol == std::string::npos || eol + 1 + 12 > h.size())
                throw Error(where(name, 0), "binary OFF header without its three counts");
            const std::uint64_t at = eol + 1;
            const auto nv = std::int32_t(le32(h, at)), nf = std::int32_t(le32(h, at + 4));
            if (nv < 0 || nf < 0)
                throw Error(where(name, at), "binary OFF counts " + std::to_string(nv) + " and " +
                                                 std::to_string(nf) + " are not both zero or more");
            fits(std::uint64_t(nv), 12, "vertex", at);     // three float32s a vertex
            fits(std::uint64_t(nf), 4, "face", at + 4);    // a corner count at least
            return;
        }
        if (t[0].find('n') != std::string::npos || t[0].find('4') != std::string::npos) ++k;  // nOFF dimension
        std::uint64_t nv = 0, nf = 0;
        if (k + 1 >= t.size() || !toCount(t[k], nv) || !toCount(t[k + 1], nf))
            throw Error(where(name, 0), "OFF header: expected vertex and face counts");
        fits(nv, 6, "vertex", 0);  // "0 0 0\n" is the shortest vertex line
        fits(nf, 4, "face", 0);
    } else if (format == ModelFormat::Ply) {
        if (h.compare(0, 3, "ply") != 0) throw Error(where(name, 0), "not a PLY file (no ply magic)");
        const std::size_t end = h.find("end_header");
        if (end == std::string::npos) throw Error(where(name, 0), "PLY header without end_header in the first 64 KiB");
        // Each element's count times the fewest bytes one element can take (its properties'
        // binary sizes, or a digit and a blank each in ASCII) must fit the file, one by one
        // and all together, so what OpenMesh reserves stays a small multiple of the file.
        std::istringstream lines(h.substr(0, end));
        std::string line;
        std::uint64_t at = 0, elementAt = 0, count = 0, perElement = 0, needed = 0;
        std::string element;
        bool ascii = false;
        auto endElement = [&] {
            if (element.empty()) return;
            const std::uint64_t per = std::max<std::uint64_t>(perElement, 1);
            fits(count, per, "PLY element '" + element + "'", elementAt);
            needed += count * per;
            if (needed > size)
                throw Error(where(name, elementAt), "PLY elements up to '" + element + "' need at least " +
                                                        std::to_string(needed) + " bytes, more than the file's " +
                                                        std::to_string(size));
        };
        while (std::getline(lines, line)) {
            auto t = tokens(line, 5);
            if (t.size() >= 2 && t[0] == "format") ascii = t[1] == "ascii";
            if (t.size() == 3 && t[0] == "element") {
                endElement();
                if (!toCount(t[2], count)) throw Error(where(name, at), "PLY element '" + t[1] + "' has a bad count");
                element = t[1];
                elementAt = at;
                perElement = 0;
            } else if (t.size() >= 3 && t[0] == "property") {
                // A list's least is its count alone (an empty list).
                perElement += ascii ? 2 : plyTypeBytes(t[1] == "list" ? t[2] : t[1]);
            }
            at += line.size() + 1;
        }
        endElement();
    } else if (format == ModelFormat::Stl) {
        const bool ascii = h.compare(0, 5, "solid") == 0 && h.find("facet") != std::string::npos;
        if (!ascii) {
            if (size < 84) throw Error(where(name, 0), "binary STL shorter than its 84-byte header");
            const std::uint64_t n = le32(h, 80);
            if (84 + 50 * n > size)
                throw Error(where(name, 80), "binary STL announces " + std::to_string(n) +
                                                 " triangles, more than its " + std::to_string(size) + " bytes hold");
        }
    } else if (format == ModelFormat::Om) {
        if (size < 16 || h.compare(0, 2, "OM") != 0) throw Error(where(name, 0), "not an OM file (no OM magic)");
        fits(le32(h, 4), 12, "vertex", 4);
        fits(le32(h, 8), 1, "face", 8);
        fits(le32(h, 12), 1, "edge", 12);
    }
}

glm::vec3 toGlm(const TriMesh::Point& p) { return {p[0], p[1], p[2]}; }

} // namespace

C3DModel readOpenMeshFile(const fs::path& path, const LoadOptions& options) {
    const std::string name = path.string();
    const std::optional<ModelFormat> found = formatForExtension(path);
    if (!found || formatInfo(*found).fromFile != &readOpenMeshFile)
        throw Error(name, "not an OFF, PLY, STL or OM file name");
    const ModelFormat format = *found;
    options.checkCancel(name);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(name, fs::exists(path, ec) ? "not a regular file" : "cannot open file");
    const std::uint64_t size = fs::file_size(path, ec);
    if (ec) throw Error(name, "cannot tell size: " + ec.message());
    checkHeader(path, format, size);

    TriMesh mesh;
    mesh.request_vertex_normals();
    mesh.request_vertex_texcoords2D();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
    {
        CaptureOpenMeshErrors capture;
        bool ok = false;
        try {
            ok = OpenMesh::IO::read_mesh(mesh, name, opt, true);
        } catch (const std::bad_alloc&) {
            throw Error(name, "out of memory while OpenMesh read the file");
        } catch (const std::exception& e) {
            throw Error(name, std::string("OpenMesh: ") + e.what());
        }
        if (!ok) {
            std::string why = capture.said();
            throw Error(name, "OpenMesh could not read the file" + (why.empty() ? std::string() : ": " + why));
        }
    }
    if (mesh.n_faces() == 0) throw Error(name, "no faces: nothing to convert");

    C3DModel m;
    m.format = format;
    m.sourceName = name;
    m.vertices.resize(mesh.n_vertices());
    const bool hasN = opt.check(OpenMesh::IO::Options::VertexNormal);
    const bool hasT = opt.check(OpenMesh::IO::Options::VertexTexCoord);
    for (auto vh : mesh.vertices()) {
        Vertex& v = m.vertices[std::size_t(vh.idx())];
        v.position = toGlm(mesh.point(vh));
        if (hasN) {
            glm::vec3 n = toGlm(mesh.normal(vh));
            float len = glm::length(n);
            v.normal = (len > 0.0f && std::isfinite(len)) ? n / len : glm::vec3(0, 0, 1);
        }
        if (hasT) v.uv = {mesh.texcoord2D(vh)[0], mesh.texcoord2D(vh)[1]};
    }
    Mesh out;
    out.name = path.stem().string();
    out.indices.reserve(mesh.n_faces() * 3);
    for (auto fh : mesh.faces())
        for (auto vh : mesh.fv_range(fh)) out.indices.push_back(std::uint32_t(vh.idx()));
    m.meshes.push_back(std::move(out));
    if (!hasN) {
        std::vector<glm::vec3> positions(m.vertices.size()), corner;
        for (std::size_t i = 0; i < positions.size(); ++i) positions[i] = m.vertices[i].position;
        const auto& idx = m.meshes[0].indices;
        std::vector<std::uint32_t> groups(idx.size() / 3, 1u);
        computeCornerNormals(positions, idx, groups, SmoothingMode::GroupId, corner);
        for (std::size_t c = 0; c < idx.size(); ++c) m.vertices[idx[c]].normal = corner[c];
    }
    options.report(1.0f);
    m.validate();
    return m;
}

} // namespace rtgi
