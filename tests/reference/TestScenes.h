#pragma once
// Tiny analytic scenes for the reference tests, built from quads.
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "reference/ReferenceScene.h"

namespace rtgi::reference::test {

struct Mesh {
    std::vector<float> xyz;
    std::vector<std::uint32_t> idx;
    glm::vec3 offset{0.0f}; // added to every vertex (the translation tests)

    void quad(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d) {
        const auto base = std::uint32_t(xyz.size() / 3);
        for (glm::vec3 v : {a, b, c, d}) {
            // Translate in double so the vertices are the nearest floats to the exact ones.
            for (int k = 0; k < 3; ++k) xyz.push_back(float(double(v[k]) + double(offset[k])));
        }
        for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) idx.push_back(base + i);
    }
    // Axis-aligned box [lo, hi], all six faces.
    void box(glm::vec3 lo, glm::vec3 hi) {
        const glm::vec3 v[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z}, {lo.x, hi.y, lo.z},
                                {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z}, {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
        quad(v[0], v[1], v[2], v[3]);
        quad(v[4], v[5], v[6], v[7]);
        quad(v[0], v[1], v[5], v[4]);
        quad(v[3], v[2], v[6], v[7]);
        quad(v[0], v[3], v[7], v[4]);
        quad(v[1], v[2], v[6], v[5]);
    }
    // The plane z = 0 over [-half, half]^2.
    void floor(float half) { quad({-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}); }
    // The plane x = h, y in [-half, half], z in [-1, half].
    void wall(float h, float half) { quad({h, -half, -1}, {h, half, -1}, {h, half, half}, {h, -half, half}); }

    ReferenceScene build() const { return ReferenceScene(xyz, idx); }
};

// AO at a point on an infinite floor at distance h from an infinite perpendicular wall:
// cosine-weighted directions project uniformly onto the unit disk and those with
// x >= a = h/R reach the wall within R, a circular segment of the disk.
inline double wallAO(double h, double radius) {
    const double a = h / radius;
    if (a >= 1.0) return 0.0;
    return (std::acos(a) - a * std::sqrt(1.0 - a * a)) / 3.14159265358979323846;
}

} // namespace rtgi::reference::test
