#include "model/Polygon.h"

#include <cmath>

#include "model/LoadLimits.h"

namespace rtgi {

namespace {

glm::vec3 newellNormal(std::span<const glm::vec3> p) {
    glm::vec3 n(0.0f);
    for (std::size_t i = 0, j = p.size() - 1; i < p.size(); j = i++) {
        n.x += (p[j].y - p[i].y) * (p[j].z + p[i].z);
        n.y += (p[j].z - p[i].z) * (p[j].x + p[i].x);
        n.z += (p[j].x - p[i].x) * (p[j].y + p[i].y);
    }
    return n;
}

double cross2(const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

bool inTriangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
    return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

} // namespace

void triangulatePolygon(std::span<const glm::vec3> points, std::vector<std::uint32_t>& out) {
    const std::size_t n = points.size();
    if (n < 3) return;
    if (n == 3) {
        out.insert(out.end(), {0u, 1u, 2u});
        return;
    }
    if (n == 4) {
        // A quad is concave at most at one corner; diagonal 0-2 is inside unless that
        // corner is 1 or 3, in which case 1-3 is.
        glm::vec3 nn = newellNormal(points);
        auto turn = [&](int i) {
            const glm::vec3& p = points[(i + 3) % 4];
            const glm::vec3& q = points[i];
            const glm::vec3& r = points[(i + 1) % 4];
            return glm::dot(glm::cross(q - p, r - q), nn);
        };
        if (turn(1) >= 0 && turn(3) >= 0) out.insert(out.end(), {0u, 1u, 2u, 0u, 2u, 3u});
        else out.insert(out.end(), {1u, 2u, 3u, 1u, 3u, 0u});
        return;
    }
    // Ear clipping is quadratic to cubic in the corner count; a hostile million-corner
    // face must not stall a load, so huge polygons (no real exporter writes them) are fanned.
    if (n > limits::kEarClipMaxCorners) {
        for (std::uint32_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {0u, i, i + 1});
        return;
    }
    // Project onto the plane perpendicular to the dominant Newell axis, keeping winding.
    glm::vec3 nn = newellNormal(points);
    glm::vec3 an = glm::abs(nn);
    int axis = (an.x > an.y && an.x > an.z) ? 0 : (an.y > an.z ? 1 : 2);
    int u = (axis + 1) % 3, v = (axis + 2) % 3;
    bool flip = nn[axis] < 0;
    std::vector<glm::dvec2> p(n);
    for (std::size_t i = 0; i < n; ++i) {
        p[i] = {points[i][u], points[i][v]};
        if (flip) p[i].x = -p[i].x;
    }
    std::vector<std::uint32_t> ring(n);
    for (std::size_t i = 0; i < n; ++i) ring[i] = std::uint32_t(i);
    std::size_t guard = 0;
    while (ring.size() > 3) {
        const std::size_t m = ring.size();
        std::size_t ear = m;
        for (std::size_t k = 0; k < m && ear == m; ++k) {
            std::uint32_t a = ring[(k + m - 1) % m], b = ring[k], c = ring[(k + 1) % m];
            if (cross2(p[a], p[b], p[c]) <= 0) continue;  // reflex or flat
            bool empty = true;
            for (std::size_t t = 0; t < m && empty; ++t) {
                std::uint32_t q = ring[t];
                if (q == a || q == b || q == c) continue;
                if (p[q] == p[a] || p[q] == p[b] || p[q] == p[c]) continue;
                if (inTriangle(p[q], p[a], p[b], p[c])) empty = false;
            }
            if (empty) ear = k;
        }
        if (ear == m) {
            // No proper ear (degenerate or self-intersecting): take the corner with the
            // largest signed area so the output stays as sane as the input allows.
            double best = -1e300;
            for (std::size_t k = 0; k < m; ++k) {
                double a2 = cross2(p[ring[(k + m - 1) % m]], p[ring[k]], p[ring[(k + 1) % m]]);
                if (a2 > best) { best = a2; ear = k; }
            }
        }
        out.insert(out.end(), {ring[(ear + m - 1) % m], ring[ear], ring[(ear + 1) % m]});
        ring.erase(ring.begin() + std::ptrdiff_t(ear));
        if (++guard > n) break;  // cannot happen; belt and braces against a hang
    }
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
}

} // namespace rtgi
