#include "model/Normals.h"

#include <algorithm>
#include <cmath>

#include "model/detail/FastAcos.h"
#include "model/detail/Scratch.h"

namespace rtgi {

namespace {

glm::vec3 unitOrZero(const glm::vec3& n) {
    float len = glm::length(n);
    if (!(len > 0.0f) || !std::isfinite(len)) return glm::vec3(0.0f);
    return n / len;
}

// The angle between edges u and v of lengths lu and lv; 0 when either has no length
// (the clamp keeps rounding from pushing the cosine out of acos's domain). Forced inline:
// GCC 12 outlines it, and inlined a face's three evaluations overlap (4 % of a load).
[[gnu::always_inline]] inline float edgeAngle(const glm::vec3& u, const glm::vec3& v, float lu, float lv) {
    if (!(lu > 0.0f) || !(lv > 0.0f)) return 0.0f;
    float c = glm::dot(u, v) / (lu * lv);
    return detail::fastAcos(std::clamp(c, -1.0f, 1.0f));
}

bool compatible(SmoothingMode mode, std::uint32_t a, std::uint32_t b) {
    if (mode == SmoothingMode::Bitmask) return (a & b) != 0;
    return a == b && a != 0;
}

// Above this many corners at one position the pairwise test would be quadratic; hostile
// files (a fan of 60,000 faces) must not make loading slow, so big stars smooth only
// corners with identical group values (sorted runs), which is exact for OBJ ids and an
// approximation for 3DS masks.
constexpr std::size_t kPairwiseLimit = 64;

struct NormalScratch {
    std::vector<glm::vec3> fn;
    std::vector<float> angle;
    std::vector<std::uint32_t> start, corners, fill;
    void trim() {
        detail::releaseIfHuge(fn);
        detail::releaseIfHuge(angle);
        detail::releaseIfHuge(start);
        detail::releaseIfHuge(corners);
        detail::releaseIfHuge(fill);
    }
};

// Unit face normals and the three corner angles of every face. The edges are formed once
// and each serves two corners (a - b is exactly -(b - a) in floating point, so the
// angles are those of the corners' own edge pairs): three edge lengths a face, not six.
void faceWeights(std::span<const glm::vec3> positions, std::span<const std::uint32_t> triangles,
                 glm::vec3* fn, float* angle) {
    const std::size_t faces = triangles.size() / 3;
    for (std::size_t f = 0; f < faces; ++f) {
        const glm::vec3& a = positions[triangles[3 * f]];
        const glm::vec3& b = positions[triangles[3 * f + 1]];
        const glm::vec3& c = positions[triangles[3 * f + 2]];
        const glm::vec3 ab = b - a, bc = c - b, ca = a - c;
        const float lab = glm::length(ab), lbc = glm::length(bc), lca = glm::length(ca);
        fn[f] = unitOrZero(glm::cross(ab, -ca));
        angle[3 * f] = edgeAngle(ab, -ca, lab, lca);
        angle[3 * f + 1] = edgeAngle(bc, -ab, lbc, lab);
        angle[3 * f + 2] = edgeAngle(ca, -bc, lca, lbc);
    }
}

// The normal of a corner that smooths with nothing: its face's, or +Z without area.
glm::vec3 flatNormal(const glm::vec3& face) {
    return glm::dot(face, face) > 0.0f ? face : glm::vec3(0.0f, 0.0f, 1.0f);
}

// A smoothed sum made unit, or false when it cancelled to nothing or overflowed (the
// corners then take flatNormal of their own faces).
bool unitSum(const glm::vec3& sum, glm::vec3& unit) {
    float len = glm::length(sum);
    if (!(len > 1e-20f) || !std::isfinite(len)) return false;
    unit = sum / len;
    return true;
}

// The corners around one position: b..e index corners, fn and angle are per face and per
// corner, groups per face.
struct Star {
    const std::uint32_t* b;
    const std::uint32_t* e;
    const glm::vec3* fn;
    const float* angle;
    const std::uint32_t* groups;
    std::uint32_t group(std::uint32_t corner) const { return groups[corner / 3]; }
    glm::vec3 weighted(std::uint32_t corner) const { return fn[corner / 3] * angle[corner]; }
};

// Corners with the same group value smooth with the same set of corners, so each distinct
// value's sum is formed once, in star order: its corners get bit-identical normals (the
// vertex dedupe then merges them) and a star costs n * distinct values, not n * n.
void smoothSmallStar(const Star& s, SmoothingMode mode, glm::vec3* out) {
    std::uint32_t seenGroup[kPairwiseLimit];
    glm::vec3 seenUnit[kPairwiseLimit];
    bool seenOk[kPairwiseLimit];
    std::size_t seen = 0;
    for (const std::uint32_t* i = s.b; i != s.e; ++i) {
        const std::uint32_t g = s.group(*i);
        // Group 0 is flat: compatible() is false for it in both modes, itself included.
        if (g == 0) {
            out[*i] = flatNormal(s.fn[*i / 3]);
            continue;
        }
        std::size_t k = 0;
        while (k < seen && seenGroup[k] != g) ++k;
        if (k == seen) {
            glm::vec3 sum(0.0f);
            for (const std::uint32_t* j = s.b; j != s.e; ++j)
                if (compatible(mode, g, s.group(*j))) sum += s.weighted(*j);
            seenGroup[k] = g;
            seenOk[k] = unitSum(sum, seenUnit[k]);
            ++seen;
        }
        out[*i] = seenOk[k] ? seenUnit[k] : flatNormal(s.fn[*i / 3]);
    }
}

// See kPairwiseLimit: runs of equal group values smooth together, nothing else.
void smoothBigStar(std::uint32_t* b, std::uint32_t* e, const Star& s, glm::vec3* out) {
    std::sort(b, e, [&](std::uint32_t x, std::uint32_t y) { return s.group(x) < s.group(y); });
    for (std::uint32_t* i = b; i != e;) {
        std::uint32_t* j = i;
        const std::uint32_t g = s.group(*i);
        while (j != e && s.group(*j) == g) ++j;
        glm::vec3 sum(0.0f), unit;
        if (g != 0)
            for (std::uint32_t* k = i; k != j; ++k) sum += s.weighted(*k);
        const bool ok = g != 0 && unitSum(sum, unit);
        for (std::uint32_t* k = i; k != j; ++k) out[*k] = ok ? unit : flatNormal(s.fn[*k / 3]);
        i = j;
    }
}

} // namespace

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    return unitOrZero(glm::cross(b - a, c - a));
}

void computeCornerNormals(std::span<const glm::vec3> positions,
                          std::span<const std::uint32_t> triangles,
                          std::span<const std::uint32_t> groups, SmoothingMode mode,
                          std::vector<glm::vec3>& out) {
    const std::size_t faces = triangles.size() / 3;
    // Every corner lies in exactly one position's star below, so every out[i] is written.
    out.resize(faces * 3);
    detail::ScratchLease<NormalScratch> scratch;
    glm::vec3* fn = detail::atLeast(scratch->fn, faces);
    float* angle = detail::atLeast(scratch->angle, faces * 3);
    faceWeights(positions, triangles, fn, angle);
    // Corners grouped by position (CSR), so each position's star is contiguous.
    std::vector<std::uint32_t>& startv = scratch->start;
    startv.assign(positions.size() + 1, 0);
    std::uint32_t* start = startv.data();
    for (std::size_t i = 0; i < faces * 3; ++i) ++start[triangles[i] + 1];
    for (std::size_t p = 0; p < positions.size(); ++p) start[p + 1] += start[p];
    std::uint32_t* corners = detail::atLeast(scratch->corners, faces * 3);
    {
        std::uint32_t* fill = detail::atLeast(scratch->fill, positions.size());
        std::copy(start, start + positions.size(), fill);
        for (std::size_t i = 0; i < faces * 3; ++i) corners[fill[triangles[i]]++] = std::uint32_t(i);
    }
    for (std::size_t p = 0; p < positions.size(); ++p) {
        std::uint32_t* b = corners + start[p];
        std::uint32_t* e = corners + start[p + 1];
        if (b == e) continue;  // a position no face uses
        const Star s{b, e, fn, angle, groups.data()};
        if (std::size_t(e - b) <= kPairwiseLimit) smoothSmallStar(s, mode, out.data());
        else smoothBigStar(b, e, s, out.data());
    }
}

} // namespace rtgi
