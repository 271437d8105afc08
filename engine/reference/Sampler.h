#pragma once
// Directions for the reference integrator: scrambled Sobol points mapped to
// cosine-weighted directions about a normal.
//
// Why this sampler:
// - The first two Sobol dimensions form a (0,2)-sequence: every prefix of length 2^k is
//   stratified in every elementary interval, so adding rays in batches (256, 512, ...)
//   keeps the set well distributed. Any prefix is still a valid estimator.
// - Nested uniform (Owen) scrambling (hash-based), with a per-pixel seed, makes each pixel's estimate
//   unbiased and independent of its neighbours (no structured error patterns across the
//   image) and deterministic for a given seed, whatever the thread count.
// - The concentric (Shirley-Chiu) disk map preserves that stratification; lifting the
//   disk point to the hemisphere (Malley's method) gives pdf cos(theta)/pi, so a binary
//   hit count divided by N estimates A(P,n) = 1/pi * integral V(w) max(w.n,0) dw.
//
//     DirectionSampler s(pixelSeed);
//     Basis b(normal);
//     glm::vec3 w = b.toWorld(cosineHemisphere(s.point(i)));
#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "reference/Hash.h"

namespace rtgi::reference {

// Sobol dimension 0 (van der Corput in base 2), as a 32-bit fixed-point fraction.
inline std::uint32_t sobol0(std::uint32_t i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x00ff00ffu) << 8) | ((i & 0xff00ff00u) >> 8);
    i = ((i & 0x0f0f0f0fu) << 4) | ((i & 0xf0f0f0f0u) >> 4);
    i = ((i & 0x33333333u) << 2) | ((i & 0xccccccccu) >> 2);
    i = ((i & 0x55555555u) << 1) | ((i & 0xaaaaaaaau) >> 1);
    return i;
}

// Sobol dimension 1: primitive polynomial x + 1, so direction number k+1 is
// v_k ^ (v_k >> 1) starting from v_0 = 2^31.
inline std::uint32_t sobol1(std::uint32_t i) {
    std::uint32_t r = 0;
    for (std::uint32_t v = 1u << 31; i; i >>= 1, v ^= v >> 1)
        if (i & 1u) r ^= v;
    return r;
}

inline std::uint32_t reverseBits(std::uint32_t i) { return sobol0(i); }

// Nested uniform (Owen) scrambling by hashing, after Burley, "Practical Hash-based Owen
// Scrambling" (JCGT 2020), which refines Laine and Karras's idea: on the bit-reversed
// value, adding a seed and xoring with products by even constants changes each bit only
// as a function of the bits below it, i.e. each original bit is flipped as a function of
// the bits above it: a nested scramble, O(1) instead of a hash per bit. An exact
// per-bit implementation cost 3M points/s, slower than Embree's rays.
inline std::uint32_t owenScramble(std::uint32_t x, std::uint64_t seed) {
    x = reverseBits(x);
    x += std::uint32_t(seed);
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return reverseBits(x);
}

// The i-th point of a pixel's scrambled 2D sequence in [0,1)^2.
class DirectionSampler {
public:
    explicit DirectionSampler(std::uint64_t seed) : seedX_(mix64(seed ^ 0x5851f42d4c957f2dull)), seedY_(mix64(seed ^ 0x14057b7ef767814full)) {}
    glm::vec2 point(std::uint32_t i) const {
        constexpr float k = 1.0f / 16777216.0f; // 2^-24: keeps the value strictly below 1
        return {float(owenScramble(sobol0(i), seedX_) >> 8) * k,
                float(owenScramble(sobol1(i), seedY_) >> 8) * k};
    }

private:
    std::uint64_t seedX_, seedY_;
};

// Concentric map of the unit square onto the unit disk, lifted to the hemisphere z >= 0.
// The disk point is also the direction's projection onto the tangent plane, which is why
// occlusion by a half-space boundary is a disk-segment area (see the wall test).
inline glm::vec3 cosineHemisphere(glm::vec2 u) {
    const float a = 2.0f * u.x - 1.0f, b = 2.0f * u.y - 1.0f;
    if (a == 0.0f && b == 0.0f) return {0.0f, 0.0f, 1.0f};
    constexpr float quarterPi = 0.78539816339744831f;
    float r, phi;
    if (std::abs(a) > std::abs(b)) {
        r = a;
        phi = quarterPi * (b / a);
    } else {
        r = b;
        phi = 2.0f * quarterPi - quarterPi * (a / b);
    }
    const float x = r * std::cos(phi), y = r * std::sin(phi);
    return {x, y, std::sqrt(std::max(0.0f, 1.0f - x * x - y * y))};
}

// Orthonormal basis about a unit normal without a branch on a "helper" axis (Duff et al.,
// "Building an Orthonormal Basis, Revisited", JCGT 2017): continuous except at z = -0.
struct Basis {
    glm::vec3 t, b, n;
    explicit Basis(glm::vec3 normal) : n(normal) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float c = n.x * n.y * a;
        t = {1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x};
        b = {c, sign + n.y * n.y * a, -n.y};
    }
    glm::vec3 toWorld(glm::vec3 local) const { return local.x * t + local.y * b + local.z * n; }
};

} // namespace rtgi::reference
