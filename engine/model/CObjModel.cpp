// Our own OBJ parser, kept because it beats the packaged ones while doing more (normals,
// vertex dedupe, the render arrays, texture paths resolved): rtgi-bench
// --benchmark_filter=Load (benchmarks/bench_loaders.cpp) loads the same file with it,
// tinyobjloader and assimp in one run. Sponza, warm, best of 5 on two busy cores (the
// ratios, taken in one run, are what counts): 181 ms against tinyobjloader's 313 ms
// (x_tinyobj 1.7) and assimp's 458 ms (x_assimp 2.5). Replace it if a ratio falls below 1.
#include "model/CObjModel.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

#include "core/Log.h"
#include "model/MtlParser.h"
#include "model/Normals.h"
#include "model/Polygon.h"
#include "model/detail/ObjChunks.h"
#include "model/detail/ObjLine.h"
#include "model/detail/Scratch.h"
#include "model/detail/Text.h"

namespace rtgi {

namespace {

using namespace detail;

constexpr std::uint32_t kNone = kObjNone;
constexpr std::size_t kMaxElements = kObjMaxElements;
using Slot = ObjSlot;

// The parse arrays, reused by the next load on this thread (see detail/Scratch.h).
struct ObjScratch {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::uint32_t> cv, ct, cn, triSlot, triGroup, head, next, vsrc, vindex, smoothTris, smoothTv,
        smoothGroups;
    std::vector<glm::vec3> corner;
    void trim() {
        detail::releaseIfHuge(pos); detail::releaseIfHuge(nrm); detail::releaseIfHuge(uv);
        detail::releaseIfHuge(cv); detail::releaseIfHuge(ct); detail::releaseIfHuge(cn);
        detail::releaseIfHuge(triSlot); detail::releaseIfHuge(triGroup); detail::releaseIfHuge(head);
        detail::releaseIfHuge(next); detail::releaseIfHuge(vsrc); detail::releaseIfHuge(vindex);
        detail::releaseIfHuge(smoothTris); detail::releaseIfHuge(smoothTv); detail::releaseIfHuge(smoothGroups);
        detail::releaseIfHuge(corner);
    }
};

class ObjParser {
public:
    ObjParser(std::string_view text, const std::string& name, const LoadOptions& opt, C3DModel& out)
        : text_(text), name_(name), opt_(opt), out_(out), pos_(s_->pos), nrm_(s_->nrm), uv_(s_->uv),
          cv_(s_->cv), ct_(s_->ct), cn_(s_->cn), triSlot_(s_->triSlot), triGroup_(s_->triGroup) {}

    void run() {
        if (!parseChunked()) {
            clearParse();
            reserve();
            parseLines();
        }
        opt_.report(0.75f);
        buildModel();
        loadMaterials();
        opt_.report(1.0f);
    }

    // The sink of detail::parseObjLine (detail/ObjLine.h).
    [[noreturn]] void fail(const std::string& what) const { throw Error(whereLine(name_, line_), what); }
    void position(glm::vec3 v) {
        if (pos_.size() >= kMaxElements) fail("too many vertices");
        pos_.push_back(v);
    }
    void texcoord(glm::vec2 v) {
        if (uv_.size() >= kMaxElements) fail("too many texture coordinates");
        uv_.push_back(v);
    }
    void normal(glm::vec3 v) {
        if (nrm_.size() >= kMaxElements) fail("too many normals");
        nrm_.push_back(v);
    }
    void group(std::string_view name) {
        group_ = name;
        slot_ = kNone;
    }
    void material(std::string_view name) {
        material_ = name;
        slot_ = kNone;
    }
    void smooth(std::uint32_t g) { smooth_ = g; }
    void mtllib(std::string_view names) { mtllibs_.emplace_back(names); }
    std::uint32_t resolve(std::int64_t i, ObjAttr a) {
        switch (a) {
        case ObjAttr::Position: return resolve(i, pos_.size(), "vertex");
        case ObjAttr::Texcoord: return resolve(i, uv_.size(), "texture coordinate");
        case ObjAttr::Normal: break;
        }
        return resolve(i, nrm_.size(), "normal");
    }
    void beginFace() { face_.clear(); }
    void corner(std::uint32_t v, std::uint32_t t, std::uint32_t n) { face_.add(v, t, n); }
    void endFace() {
        const std::size_t k = face_.v.size();
        if (k < 3) return;  // a point or a line
        if (slot_ == kNone) slot_ = findSlot();
        anyMissingNormal_ |= face_.missingNormal;
        if (k == 3) {
            emit(0, 1, 2);
            return;
        }
        poly_.resize(k);
        for (std::size_t i = 0; i < k; ++i) poly_[i] = pos_[face_.v[i]];
        local_.clear();
        triangulatePolygon(poly_, local_);
        for (std::size_t i = 0; i + 2 < local_.size(); i += 3) emit(local_[i], local_[i + 1], local_[i + 2]);
    }

private:
    std::string_view text_;
    const std::string& name_;
    const LoadOptions& opt_;
    C3DModel& out_;
    std::uint64_t line_ = 0;

    detail::ScratchLease<ObjScratch> s_;
    std::vector<glm::vec3>&pos_, &nrm_;
    std::vector<glm::vec2>& uv_;
    // Per triangle corner: position, uv, normal indices (kNone when absent).
    std::vector<std::uint32_t>&cv_, &ct_, &cn_;
    std::vector<std::uint32_t>&triSlot_, &triGroup_;
    std::vector<Slot> slots_;
    std::vector<std::string> mtllibs_;
    std::string group_ = "default", material_;
    std::uint32_t slot_ = kNone;
    std::uint32_t smooth_ = 0;
    bool anyMissingNormal_ = false;

    // Reused per face, so faces allocate nothing.
    ObjFace face_;
    std::vector<std::uint32_t> local_;
    std::vector<glm::vec3> poly_;

    void clearParse() {
        for (auto* v : {&cv_, &ct_, &cn_, &triSlot_, &triGroup_}) v->clear();
        pos_.clear();
        nrm_.clear();
        uv_.clear();
        slots_.clear();
        mtllibs_.clear();
        anyMissingNormal_ = false;
    }

    // The chunked parse on several threads (detail/ObjChunks.h), where it applies and
    // the file is one it takes on; false: parse serially. It sizes the arrays as they
    // come from the last load (not cleared: it writes every element, and growing a
    // cleared array would zero it first) to what this file holds.
    bool parseChunked() {
        const std::size_t bytes = objChunkBytes(text_.size(), opt_);
        if (!bytes) return false;
        ObjArrays a{pos_, nrm_, uv_, cv_, ct_, cn_, triSlot_, triGroup_, slots_, mtllibs_, anyMissingNormal_};
        if (parseObjChunked(text_, name_, opt_, bytes, a)) return true;
        // It gave up (an error, most likely): the serial parse says what and where.
        return false;
    }

    void reserve() {
        // Rough per-line sizes of typical exporters; over-reserving costs address space,
        // not memory, and avoids most regrowth copies.
        std::size_t est = text_.size() / 40 + 16;
        pos_.reserve(est / 2);
        uv_.reserve(est / 2);
        cv_.reserve(est * 3);
        ct_.reserve(est * 3);
        cn_.reserve(est * 3);
        triSlot_.reserve(est);
        triGroup_.reserve(est);
    }

    void parseLines() {
        const char* p = text_.data();
        const char* end = p + text_.size();
        std::uint64_t nextReport = 1 << 16;
        while (p < end) {
            ++line_;
            // The file's bytes come from the page cache untouched by the CPU; asking for
            // them a few KiB ahead hides most of the miss latency (the hardware
            // prefetcher stops at every 4 KiB page).
            __builtin_prefetch(p + 4096);
            const char* eol = findNewline(p, end);
            if (line_ >= nextReport) {
                nextReport = line_ + (1 << 16);
                opt_.checkCancel(name_);
                opt_.report(0.7f * float(double(p - text_.data()) / double(text_.size())));
            }
            parseObjLine(skipSpace(p, eol), eol, *this);
            p = eol + (eol < end ? 1 : 0);
        }
    }

    std::uint32_t resolve(std::int64_t i, std::size_t count, const char* what) {
        if (i > 0 && std::uint64_t(i) <= count) return std::uint32_t(i - 1);
        if (i < 0 && std::uint64_t(-i) <= count) return std::uint32_t(std::int64_t(count) + i);
        fail(std::string(what) + " index " + std::to_string(i) + " out of range (" +
             std::to_string(count) + " defined so far)");
    }

    void emit(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
        if (triSlot_.size() >= kMaxElements / 3) fail("too many triangles");
        for (std::uint32_t i : {a, b, c}) {
            cv_.push_back(face_.v[i]);
            ct_.push_back(face_.t[i]);
            cn_.push_back(face_.n[i]);
        }
        triSlot_.push_back(slot_);
        triGroup_.push_back(smooth_);
        ++slots_[slot_].triangles;
    }

    std::uint32_t findSlot() {
        for (std::size_t i = slots_.size(); i-- > 0;)
            if (slots_[i].group == group_ && slots_[i].material == material_) return std::uint32_t(i);
        slots_.push_back({group_, material_, 0});
        return std::uint32_t(slots_.size() - 1);
    }

    void computeMissingNormals() {
        // Only triangles with a corner lacking a normal take part; corners that have one
        // keep it. A face in smoothing group 0 is flat: its missing corners get its face
        // normal (+Z when it has no area), one new normal per face. Faces in groups
        // smooth only with faces of the same group (never with group 0 or with faces
        // whose corners all have normals), so they go to computeCornerNormals alone.
        std::vector<std::uint32_t>& tris = s_->smoothTris;
        std::vector<std::uint32_t>& tv = s_->smoothTv;
        std::vector<std::uint32_t>& groups = s_->smoothGroups;
        tris.clear();
        tv.clear();
        groups.clear();
        const std::size_t n = triSlot_.size();
        std::size_t flat = 0;
        for (std::size_t f = 0; f < n; ++f)
            if (cn_[3 * f] == kNone || cn_[3 * f + 1] == kNone || cn_[3 * f + 2] == kNone) {
                if (triGroup_[f] == 0) ++flat;
                else tris.push_back(std::uint32_t(f));
            }
        if (nrm_.size() + flat >= kMaxElements) fail("too many normals");
        nrm_.reserve(nrm_.size() + flat);
        for (std::size_t f = 0; f < n; ++f) {
            std::uint32_t* c = &cn_[3 * f];
            if (triGroup_[f] != 0 || (c[0] != kNone && c[1] != kNone && c[2] != kNone)) continue;
            glm::vec3 fn = faceNormal(pos_[cv_[3 * f]], pos_[cv_[3 * f + 1]], pos_[cv_[3 * f + 2]]);
            if (fn == glm::vec3(0.0f)) fn = glm::vec3(0.0f, 0.0f, 1.0f);
            const std::uint32_t id = std::uint32_t(nrm_.size());
            nrm_.push_back(fn);
            for (int k = 0; k < 3; ++k)
                if (c[k] == kNone) c[k] = id;
        }
        if (tris.empty()) return;
        tv.reserve(3 * tris.size());
        groups.reserve(tris.size());
        for (std::uint32_t f : tris) {
            tv.insert(tv.end(), {cv_[3 * f], cv_[3 * f + 1], cv_[3 * f + 2]});
            groups.push_back(triGroup_[f]);
        }
        std::vector<glm::vec3>& corner = s_->corner;
        computeCornerNormals(pos_, tv, groups, SmoothingMode::GroupId, corner);
        if (nrm_.size() + corner.size() >= kMaxElements) fail("too many normals");
        nrm_.reserve(nrm_.size() + corner.size());
        for (std::size_t i = 0; i < tris.size(); ++i)
            for (int k = 0; k < 3; ++k) {
                std::uint32_t& cn = cn_[3 * std::size_t(tris[i]) + k];
                if (cn != kNone) continue;
                cn = std::uint32_t(nrm_.size());
                nrm_.push_back(corner[3 * i + k]);
            }
    }

    void buildModel() {
        if (anyMissingNormal_) computeMissingNormals();
        // Vertices are unique (position, uv index, normal value) triples. Each position
        // chains the vertices made from it so far (newest first); a corner compares with
        // those few. One linear pass; the chains' arrays are reused scratch. A hostile
        // star (more than kChainLimit distinct vertices at one position) stops searching
        // and gives the corner a vertex of its own, which is still a correct model.
        constexpr int kChainLimit = 64;
        const std::size_t corners = cv_.size();
        const std::size_t np = pos_.size();
        s_->head.assign(np, kNone);
        std::uint32_t* head = s_->head.data();
        std::uint32_t* next = detail::atLeast(s_->next, corners);
        std::uint32_t* vsrc = detail::atLeast(s_->vsrc, corners);     // vertex -> a corner
        std::uint32_t* vindex = detail::atLeast(s_->vindex, corners); // corner -> vertex
        const std::uint32_t* cv = cv_.data();
        const std::uint32_t* ct = ct_.data();
        const std::uint32_t* cn = cn_.data();
        const glm::vec3* nrm = nrm_.data();
        std::uint32_t made = 0;
        for (std::size_t c = 0; c < corners; ++c) {
            const std::uint32_t p = cv[c], t = ct[c], nn = cn[c];
            std::uint32_t v = head[p];
            int depth = 0;
            while (v != kNone && depth < kChainLimit) {
                const std::uint32_t o = vsrc[v];
                if (ct[o] == t && (cn[o] == nn || nrm[cn[o]] == nrm[nn])) break;
                v = next[v];
                ++depth;
            }
            if (v == kNone || depth == kChainLimit) {
                v = made++;
                vsrc[v] = std::uint32_t(c);
                next[v] = head[p];
                head[p] = v;
            }
            vindex[c] = v;
        }
        out_.vertices.resize(made);
        Vertex* out = out_.vertices.data();
        const glm::vec3* pos = pos_.data();
        const glm::vec2* uv = uv_.data();
        for (std::uint32_t v = 0; v < made; ++v) {
            const std::uint32_t c = vsrc[v];
            Vertex& o = out[v];
            o.position = pos[cv[c]];
            o.uv = ct[c] != kNone ? uv[ct[c]] : glm::vec2(0.0f);
            glm::vec3 n = nrm[cn[c]];
            float len = glm::length(n);
            // Files store unnormalised or zero normals; the renderer wants unit ones.
            o.normal = (len > 0.0f && std::isfinite(len)) ? n / len : glm::vec3(0, 0, 1);
        }
        out_.meshes.resize(slots_.size());
        for (std::size_t s = 0; s < slots_.size(); ++s) {
            out_.meshes[s].name = slots_[s].group;
            out_.meshes[s].indices.resize(slots_[s].triangles * 3);
        }
        std::vector<std::uint32_t*> fillAt(slots_.size());
        for (std::size_t s = 0; s < slots_.size(); ++s) fillAt[s] = out_.meshes[s].indices.data();
        const std::uint32_t* triSlot = triSlot_.data();
        for (std::size_t f = 0; f < triSlot_.size(); ++f) {
            std::uint32_t*& d = fillAt[triSlot[f]];
            d[0] = vindex[3 * f];
            d[1] = vindex[3 * f + 1];
            d[2] = vindex[3 * f + 2];
            d += 3;
        }
    }

    void loadMaterials() {
        std::vector<MtlMaterial> lib;
        for (const auto& name : mtllibs_) {
            std::optional<std::vector<std::byte>> bytes;
            if (opt_.readFile) bytes = opt_.readFile(name);
            if (!bytes) {
                // "mtllib a.mtl b.mtl" names two files; a name with spaces names one.
                bool any = false;
                const char* q = name.data();
                const char* qe = q + name.size();
                if (opt_.readFile && name.find(' ') != std::string::npos) {
                    while ((q = skipSpace(q, qe)) < qe) {
                        const char* t = skipToken(q, qe);
                        std::string part(q, std::size_t(t - q));
                        q = t;
                        if (auto b = opt_.readFile(part)) {
                            append(lib, *b, part);
                            any = true;
                        }
                    }
                }
                if (!any) logWarning(name_ + ": material library '" + name + "' not found");
                continue;
            }
            append(lib, *bytes, name);
        }
        for (auto& m : lib) {
            Material mat = m.material;
            for (int r = 0; r < kTextureRoleCount; ++r)
                if (!m.textureNames[r].empty()) mat.textures[r] = textureIndex(m.textureNames[r]);
            out_.materials.push_back(std::move(mat));
        }
        for (std::size_t s = 0; s < slots_.size(); ++s) {
            const std::string& want = slots_[s].material;
            if (want.empty()) continue;
            int found = -1;
            for (std::size_t i = 0; i < out_.materials.size() && found < 0; ++i)
                if (out_.materials[i].name == want) found = int(i);
            if (found < 0) {
                logWarning(name_ + ": material '" + want + "' is not defined; using a default");
                Material d;
                d.name = want;
                out_.materials.push_back(d);
                found = int(out_.materials.size() - 1);
            }
            out_.meshes[s].material = found;
        }
    }

    void append(std::vector<MtlMaterial>& lib, const std::vector<std::byte>& bytes, const std::string& name) {
        std::string storage;
        auto text = decodeText(bytes, storage);
        auto more = parseMtl(text, name);
        for (auto& m : more) lib.push_back(std::move(m));
    }

    int textureIndex(const std::string& name) {
        for (std::size_t i = 0; i < out_.textures.size(); ++i)
            if (out_.textures[i].name == name) return int(i);
        out_.textures.push_back({name, {}});
        return int(out_.textures.size() - 1);
    }
};

} // namespace

CObjModel::CObjModel(std::span<const std::byte> data, const std::string& name, const LoadOptions& options) {
    format = ModelFormat::Obj;
    sourceName = name;
    std::string storage;
    std::string_view text = detail::decodeText(data, storage);
    // Nothing but whitespace is not a model; a file with vertices and no faces is one.
    if (text.find_first_not_of(" \t\r\n\v\f") == std::string_view::npos)
        throw Error(whereLine(name, 1), "empty file");
    ObjParser(text, name, options, *this).run();
}

} // namespace rtgi
