#include "model/detail/ObjChunks.h"

#include <algorithm>
#include <atomic>
#include <mutex>

#include "core/ParallelFor.h"
#include "model/Polygon.h"
#include "model/detail/ObjLine.h"
#include "model/detail/Scratch.h"

namespace rtgi::detail {

namespace {

// Below this a file parses in a few milliseconds; threads would not pay for themselves.
constexpr std::size_t kParallelFrom = std::size_t(1) << 20;
constexpr std::size_t kMinChunk = std::size_t(128) << 10;

// Thrown inside a chunk for whatever sends the load back to the serial parser.
struct GiveUp {};

// A mesh slot as a chunk sees it: a group and material of its own, or (own* false) the
// ones in force where the chunk starts, known only at the join.
struct LocalSlot {
    bool ownGroup, ownMaterial;
    std::string group, material;
    std::size_t triangles;
};

// A polygon with a corner defined in an earlier chunk, whose positions may not be in
// place while the chunks are read. Its corners wait in the corner slots of its own
// triangles (a k-gon has 3(k - 2) >= k of them).
struct Deferred {
    std::uint32_t firstTriangle, corners;  // firstTriangle counts from the chunk's first
};

struct Chunk {
    const char* begin = nullptr;
    const char* end = nullptr;
    ObjCounts count;                        // what its lines add (the counting pass)
    std::size_t base[3] = {0, 0, 0};        // per ObjAttr, the count before the chunk
    std::size_t baseTri = 0;
    std::vector<LocalSlot> slots;
    std::vector<std::string> mtllibs;
    std::vector<Deferred> deferred;
    // The state the chunk leaves behind, where it set it.
    bool ownGroup = false, ownMaterial = false, ownSmooth = false;
    std::string group, material;
    std::uint32_t smooth = 0;
    std::size_t inheritSmooth = 0;  // leading triangles in the previous chunk's s group
    bool missingNormal = false;
    // Set by the join.
    std::vector<std::uint32_t> slotMap;  // slots -> ObjArrays::slots
    std::uint32_t smoothBefore = 0;

    void reset(const char* b, const char* e) {
        begin = b;
        end = e;
        count = {};
        slots.clear();
        mtllibs.clear();
        deferred.clear();
        slotMap.clear();
        ownGroup = ownMaterial = ownSmooth = missingNormal = false;
        smooth = 0;
        inheritSmooth = 0;
    }
};

// The chunks of the last load on this thread, reused like the serial parser's arrays.
struct ChunkScratch {
    std::vector<Chunk> chunks;
    void trim() {
        // Tiny test chunks leave many; keep what a real load would use.
        if (chunks.size() > 256) std::vector<Chunk>().swap(chunks);
    }
};

template <class Line>
void eachLine(const char* p, const char* end, Line&& line) {
    while (p < end) {
        __builtin_prefetch(p + 4096);  // see ObjParser::parseLines
        const char* eol = findNewline(p, end);
        line(skipSpace(p, eol), eol);
        p = eol + (eol < end ? 1 : 0);
    }
}

// Reads one chunk straight into its place in the output arrays (the sink of
// parseObjLine, detail/ObjLine.h). Every index is checked and resolved against the
// count defined before its line, as in the serial parse: the counting pass knows it.
class ChunkReader {
public:
    ChunkReader(Chunk& c, ObjArrays& out)
        : c_(c), out_(out), pos_(out.pos.data() + c.base[0]), uv_(out.uv.data() + c.base[1]),
          nrm_(out.nrm.data() + c.base[2]), cv_(out.cv.data() + 3 * c.baseTri), ct_(out.ct.data() + 3 * c.baseTri),
          cn_(out.cn.data() + 3 * c.baseTri), triSlot_(out.triSlot.data() + c.baseTri),
          triGroup_(out.triGroup.data() + c.baseTri) {}

    void read(const LoadOptions& opt, const std::string& name, const std::atomic<bool>& stop) {
        opt.checkCancel(name);
        std::uint32_t line = 0;
        eachLine(c_.begin, c_.end, [&](const char* p, const char* e) {
            if ((++line & 0xFFF) == 0) {
                opt.checkCancel(name);
                if (stop.load(std::memory_order_relaxed)) throw GiveUp{};  // another chunk did
            }
            parseObjLine(p, e, *this);
        });
        // The counting pass saw the same lines; a difference would be a bug, not a file.
        if (n_[0] != c_.count.positions || n_[1] != c_.count.texcoords || n_[2] != c_.count.normals ||
            tri_ != c_.count.triangles)
            throw GiveUp{};
        if (!c_.ownSmooth) c_.inheritSmooth = tri_;
    }

    [[noreturn]] void fail(const char*) { throw GiveUp{}; }
    void position(glm::vec3 v) { pos_[take(0, c_.count.positions)] = v; }
    void texcoord(glm::vec2 v) { uv_[take(1, c_.count.texcoords)] = v; }
    void normal(glm::vec3 v) { nrm_[take(2, c_.count.normals)] = v; }
    void group(std::string_view n) {
        c_.group = n;
        c_.ownGroup = true;
        slot_ = kObjNone;
    }
    void material(std::string_view n) {
        c_.material = n;
        c_.ownMaterial = true;
        slot_ = kObjNone;
    }
    void smooth(std::uint32_t g) {
        if (!c_.ownSmooth) c_.inheritSmooth = tri_;
        c_.ownSmooth = true;
        c_.smooth = g;
    }
    void mtllib(std::string_view v) { c_.mtllibs.emplace_back(v); }
    std::uint32_t resolve(std::int64_t i, ObjAttr a) {
        const std::size_t count = c_.base[int(a)] + n_[int(a)];
        if (i > 0 && std::uint64_t(i) <= count) return std::uint32_t(i - 1);
        if (i < 0 && std::uint64_t(-i) <= count) return std::uint32_t(std::int64_t(count) + i);
        fail("index out of range");
    }
    void beginFace() { face_.clear(); }
    void corner(std::uint32_t v, std::uint32_t t, std::uint32_t n) { face_.add(v, t, n); }
    void endFace() {
        const std::size_t k = face_.v.size();
        if (k < 3) return;  // a point or a line
        if (tri_ + (k - 2) > c_.count.triangles) fail("more triangles than counted");
        if (slot_ == kObjNone) slot_ = findSlot();
        c_.missingNormal |= face_.missingNormal;
        const std::size_t at = 3 * tri_;
        if (k == 3) {
            for (std::size_t i = 0; i < 3; ++i) put(at + i, i);
        } else if (std::all_of(face_.v.begin(), face_.v.end(), [&](std::uint32_t v) { return v >= c_.base[0]; })) {
            // Its corners are this chunk's, already in place: triangulate as the serial
            // parse does.
            points_.resize(k);
            for (std::size_t i = 0; i < k; ++i) points_[i] = out_.pos[face_.v[i]];
            local_.clear();
            triangulatePolygon(points_, local_);
            if (local_.size() != 3 * (k - 2)) fail("triangulation");  // it always gives n - 2
            for (std::size_t j = 0; j < local_.size(); ++j) put(at + j, local_[j]);
        } else {
            for (std::size_t i = 0; i < k; ++i) put(at + i, i);
            c_.deferred.push_back({std::uint32_t(tri_), std::uint32_t(k)});
        }
        std::fill_n(triSlot_ + tri_, k - 2, slot_);
        std::fill_n(triGroup_ + tri_, k - 2, c_.ownSmooth ? c_.smooth : 0);
        tri_ += k - 2;
        c_.slots[slot_].triangles += k - 2;
    }

private:
    Chunk& c_;
    ObjArrays& out_;
    glm::vec3* pos_;
    glm::vec2* uv_;
    glm::vec3* nrm_;
    std::uint32_t *cv_, *ct_, *cn_, *triSlot_, *triGroup_;
    std::size_t n_[3] = {0, 0, 0};  // elements read, per ObjAttr
    std::size_t tri_ = 0;
    std::uint32_t slot_ = kObjNone;
    ObjFace face_;
    std::vector<std::uint32_t> local_;
    std::vector<glm::vec3> points_;

    // The next element of attribute a; never beyond what the counting pass made room for.
    std::size_t take(int a, std::size_t counted) {
        if (n_[a] == counted) fail("more elements than counted");
        return n_[a]++;
    }

    void put(std::size_t slot, std::size_t corner) {
        cv_[slot] = face_.v[corner];
        ct_[slot] = face_.t[corner];
        cn_[slot] = face_.n[corner];
    }

    std::uint32_t findSlot() {
        const bool og = c_.ownGroup, om = c_.ownMaterial;
        for (std::size_t i = c_.slots.size(); i-- > 0;) {
            const LocalSlot& s = c_.slots[i];
            if (s.ownGroup == og && s.ownMaterial == om && (!og || s.group == c_.group) &&
                (!om || s.material == c_.material))
                return std::uint32_t(i);
        }
        c_.slots.push_back({og, om, og ? c_.group : std::string(), om ? c_.material : std::string(), 0});
        return std::uint32_t(c_.slots.size() - 1);
    }
};

// Cuts the text into chunks of about `bytes`, each ending just after a '\n' (or at the
// end), so every chunk holds whole lines, the lines the serial parser sees.
void cut(std::string_view text, std::size_t bytes, std::vector<Chunk>& chunks) {
    const char* end = text.data() + text.size();
    std::size_t used = 0;
    for (const char* b = text.data(); b < end;) {
        const char* e = b + std::min(bytes, std::size_t(end - b));
        if (e < end && e[-1] != '\n') {
            e = findNewline(e, end);
            e += e < end ? 1 : 0;
        }
        if (used == chunks.size()) chunks.emplace_back();
        chunks[used++].reset(b, e);
        b = e;
    }
    chunks.resize(used);
}

// Where each chunk's elements go; sizes the output arrays (as they come: every element
// is written). False: too many elements, which the serial parse reports.
bool layOut(std::vector<Chunk>& chunks, ObjArrays& out) {
    std::size_t total[3] = {0, 0, 0}, triangles = 0;
    for (Chunk& c : chunks) {
        const std::size_t count[3] = {c.count.positions, c.count.texcoords, c.count.normals};
        for (int a = 0; a < 3; ++a) {
            c.base[a] = total[a];
            total[a] += count[a];
        }
        c.baseTri = triangles;
        triangles += c.count.triangles;
    }
    if (std::max({total[0], total[1], total[2]}) > kObjMaxElements || triangles > kObjMaxElements / 3) return false;
    out.pos.resize(total[0]);
    out.uv.resize(total[1]);
    out.nrm.resize(total[2]);
    for (auto* v : {&out.cv, &out.ct, &out.cn}) v->resize(3 * triangles);
    out.triSlot.resize(triangles);
    out.triGroup.resize(triangles);
    return true;
}

// The serial parser's findSlot, over the joined slots.
std::uint32_t globalSlot(std::vector<ObjSlot>& slots, const std::string& group, const std::string& material,
                         std::size_t triangles) {
    for (std::size_t i = slots.size(); i-- > 0;)
        if (slots[i].group == group && slots[i].material == material) {
            slots[i].triangles += triangles;
            return std::uint32_t(i);
        }
    slots.push_back({group, material, triangles});
    return std::uint32_t(slots.size() - 1);
}

// In file order: the state each chunk's leading faces inherit, and which slots its
// slots are (made in order of first face, as the serial parse makes them).
void join(std::vector<Chunk>& chunks, ObjArrays& out) {
    std::string group = "default", material;
    std::uint32_t smooth = 0;
    out.slots.clear();
    out.mtllibs.clear();
    out.anyMissingNormal = false;
    for (Chunk& c : chunks) {
        c.slotMap.resize(c.slots.size());
        for (std::size_t i = 0; i < c.slots.size(); ++i) {
            const LocalSlot& s = c.slots[i];
            c.slotMap[i] = globalSlot(out.slots, s.ownGroup ? s.group : group, s.ownMaterial ? s.material : material,
                                      s.triangles);
        }
        c.smoothBefore = smooth;
        if (c.ownGroup) group = c.group;
        if (c.ownMaterial) material = c.material;
        if (c.ownSmooth) smooth = c.smooth;
        out.mtllibs.insert(out.mtllibs.end(), c.mtllibs.begin(), c.mtllibs.end());
        out.anyMissingNormal |= c.missingNormal;
    }
}

// What the join settles: a chunk's slots and leading smoothing groups, and its polygons
// that use positions of earlier chunks (all in place by the join). False: a triangulation came
// out with other than n - 2 triangles (it cannot; the slots for them must be filled).
bool finish(const Chunk& c, ObjArrays& out) {
    std::uint32_t* triSlot = out.triSlot.data() + c.baseTri;
    for (std::size_t t = 0; t < c.count.triangles; ++t) triSlot[t] = c.slotMap[triSlot[t]];
    std::fill_n(out.triGroup.begin() + std::ptrdiff_t(c.baseTri), c.inheritSmooth, c.smoothBefore);
    std::uint32_t* corners[3] = {out.cv.data(), out.ct.data(), out.cn.data()};
    std::vector<std::uint32_t> waiting[3], local;
    std::vector<glm::vec3> points;
    for (const Deferred& d : c.deferred) {
        const std::size_t at = 3 * (c.baseTri + d.firstTriangle);
        for (int a = 0; a < 3; ++a) waiting[a].assign(corners[a] + at, corners[a] + at + d.corners);
        points.resize(d.corners);
        for (std::size_t i = 0; i < d.corners; ++i) points[i] = out.pos[waiting[0][i]];
        local.clear();
        triangulatePolygon(points, local);
        if (local.size() != 3 * (std::size_t(d.corners) - 2)) return false;
        for (std::size_t j = 0; j < local.size(); ++j)
            for (int a = 0; a < 3; ++a) corners[a][at + j] = waiting[a][local[j]];
    }
    return true;
}

} // namespace

std::size_t objChunkBytes(std::size_t size, const LoadOptions& opt) {
    if (opt.objChunkBytes) return opt.objChunkBytes;
    const unsigned threads = parallelThreads();
    if (threads < 2 || size < kParallelFrom) return 0;
    // A few chunks a thread, so a slow one (polygons, long lines) does not hold up the
    // rest; every chunk costs a little at the join.
    return std::max(kMinChunk, size / (4 * std::size_t(threads)) + 1);
}

bool parseObjChunked(std::string_view text, const std::string& name, const LoadOptions& opt,
                     std::size_t chunkBytes, ObjArrays& out) {
    ScratchLease<ChunkScratch> scratch;
    std::vector<Chunk>& chunks = scratch->chunks;
    cut(text, chunkBytes, chunks);

    // Counting first lets every chunk write straight into the output: no chunk-sized
    // copies, whose fresh pages would cost a cold load more than the count does.
    parallelFor(chunks.size(), [&](std::size_t i) {
        Chunk& c = chunks[i];
        eachLine(c.begin, c.end, [&](const char* p, const char* e) { countObjLine(p, e, c.count); });
    });
    if (!layOut(chunks, out)) return false;

    std::atomic<bool> gaveUp{false};
    std::mutex progressMutex;  // keeps the reported fraction rising
    std::size_t done = 0;
    parallelFor(chunks.size(), [&](std::size_t i) {
        Chunk& c = chunks[i];
        if (gaveUp.load(std::memory_order_relaxed)) return;
        try {
            ChunkReader(c, out).read(opt, name, gaveUp);
        } catch (const GiveUp&) {
            gaveUp.store(true, std::memory_order_relaxed);
            return;
        }
        std::lock_guard lock(progressMutex);
        done += std::size_t(c.end - c.begin);
        opt.report(0.7f * float(double(done) / double(text.size())));
    });
    if (gaveUp.load()) return false;

    join(chunks, out);
    std::atomic<bool> finished{true};
    parallelFor(chunks.size(), [&](std::size_t i) {
        if (!finish(chunks[i], out)) finished.store(false, std::memory_order_relaxed);
    });
    return finished.load();
}

} // namespace rtgi::detail
