#include "model/Normals.h"

#include <algorithm>
#include <cmath>

#include "model/detail/Scratch.h"

namespace rtgi {

glm::vec3 faceNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    glm::vec3 n = glm::cross(b - a, c - a);
    float len = glm::length(n);
    if (!(len > 0.0f) || !std::isfinite(len)) return glm::vec3(0.0f);
    return n / len;
}

namespace {

float cornerAngle(const glm::vec3& p, const glm::vec3& q, const glm::vec3& r) {
    glm::vec3 u = q - p, v = r - p;
    float lu = glm::length(u), lv = glm::length(v);
    if (!(lu > 0.0f) || !(lv > 0.0f)) return 0.0f;
    float c = glm::dot(u, v) / (lu * lv);
    return std::acos(std::clamp(c, -1.0f, 1.0f));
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

} // namespace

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
    for (std::size_t f = 0; f < faces; ++f) {
        const glm::vec3& a = positions[triangles[3 * f]];
        const glm::vec3& b = positions[triangles[3 * f + 1]];
        const glm::vec3& c = positions[triangles[3 * f + 2]];
        fn[f] = faceNormal(a, b, c);
        angle[3 * f] = cornerAngle(a, b, c);
        angle[3 * f + 1] = cornerAngle(b, c, a);
        angle[3 * f + 2] = cornerAngle(c, a, b);
    }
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
    auto group = [&](std::uint32_t corner) { return groups[corner / 3]; };
    for (std::size_t p = 0; p < positions.size(); ++p) {
        std::uint32_t* b = corners + start[p];
        std::uint32_t* e = corners + start[p + 1];
        std::size_t n = std::size_t(e - b);
        if (n == 0) continue;
        if (n <= kPairwiseLimit) {
            for (std::uint32_t* i = b; i != e; ++i) {
                glm::vec3 sum = fn[*i / 3] * angle[*i];
                std::uint32_t g = group(*i);
                for (std::uint32_t* j = b; j != e; ++j)
                    if (j != i && compatible(mode, g, group(*j))) sum += fn[*j / 3] * angle[*j];
                out[*i] = sum;
            }
        } else {
            std::sort(b, e, [&](std::uint32_t x, std::uint32_t y) { return group(x) < group(y); });
            for (std::uint32_t* i = b; i != e;) {
                std::uint32_t* j = i;
                std::uint32_t g = group(*i);
                while (j != e && group(*j) == g) ++j;
                if (g == 0) {
                    for (std::uint32_t* k = i; k != j; ++k) out[*k] = fn[*k / 3];
                } else {
                    glm::vec3 sum(0.0f);
                    for (std::uint32_t* k = i; k != j; ++k) sum += fn[*k / 3] * angle[*k];
                    for (std::uint32_t* k = i; k != j; ++k) out[*k] = sum;
                }
                i = j;
            }
        }
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
        float len = glm::length(out[i]);
        if (len > 1e-20f && std::isfinite(len)) out[i] /= len;
        else if (glm::dot(fn[i / 3], fn[i / 3]) > 0.0f) out[i] = fn[i / 3];
        else out[i] = glm::vec3(0.0f, 0.0f, 1.0f);
    }
}

} // namespace rtgi
