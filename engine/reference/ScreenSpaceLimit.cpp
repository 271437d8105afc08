#include "reference/ScreenSpaceLimit.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>

#include "core/Error.h"
#include "core/Log.h"
#include "core/ParallelFor.h"
#include "reference/DeepScreen.h"
#include "reference/PixelRays.h"

namespace rtgi::reference {
namespace {

// Bumped whenever a change alters the values, so old cache files are never read.
constexpr std::uint32_t kAlgorithmVersion = 4;
constexpr char kMagic[8] = {'R', 'T', 'G', 'I', 'S', 'S', 'L', '1'};
// A tangent plane closer than this to edge-on (cosine with the eye ray) is not trusted;
// nor is an extrapolated depth nearer than the pixel's own by more than kMaxPlaneRatio. One
// further away is trusted however far: a sample in front of a receding plane (a floor
// towards the horizon, where one pixel spans depths without bound) is in front of it, and
// the pixel's own depth would have it occluded by the floor it floats above.
constexpr float kEdgeOnCosine = 0.002f;
constexpr float kMaxPlaneRatio = 2.0f;
// The least cosine the own-depth bias divides by (a surface exactly edge-on to the eye).
constexpr float kMinFacing = 1e-6f;
// Samples a ray at most: a ray longer than this in pixels is sampled more sparsely.
constexpr int kMaxSteps = 8192;

// One covered pixel's surface as the march reads it: its tangent plane n.x = c (n unit
// length), its own depth and its depth bias; and the bias where only its own depth is
// compared (the plane untrusted): the surface a pixel shows spans a depth range of about
// one footprint over the cosine between its normal and the eye ray (a floor seen at a
// grazing angle, one pixel covering depths without bound), so half of that.
struct PixelSurface {
    glm::vec3 n{0.0f};
    float c = 0, depth = 0, bias = 0, ownDepthBias = 0;
};

// The surface a sample is compared with: a depth and the bias beyond which it occludes.
struct SurfaceAt {
    float depth = 0, bias = 0;
};

// One depth layer's surfaces, as the march reads them.
std::vector<PixelSurface> surfaces(const GBufferSamples& g, const ScreenProjection& p, float footprint, float biasPixels) {
    std::vector<PixelSurface> out(g.position.size());
    for (std::size_t j = 0; j < out.size(); ++j) {
        if (!g.covered[j]) continue;
        const float len = glm::length(g.normal[j]);
        PixelSurface& s = out[j];
        s.n = len > 0.0f && std::isfinite(len) ? g.normal[j] / len : glm::vec3(0.0f);
        s.c = glm::dot(s.n, g.position[j]);
        s.depth = -g.position[j].z;
        s.bias = biasPixels * footprint * (p.ortho ? 1.0f : s.depth);
        const glm::vec3 eye = p.ortho ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::normalize(g.position[j]);
        const float facing = len > 0.0f ? std::abs(glm::dot(s.n, eye)) : 1.0f;
        s.ownDepthBias = s.bias / std::max(facing, kMinFacing);
    }
    return out;
}

// The depth buffer and camera, as the march reads them: the G-buffer's layer, or with a
// DeepScreen its first layer over the image and the guard band, and its second layer.
struct HeightField {
    int width, height;   // of the image (the projection's)
    int band;            // guard band, pixels beyond each side
    int fieldWidth;      // width + 2 band
    ScreenProjection projection;
    glm::vec2 extent;    // of the field in NDC: 1 without a band
    const std::vector<std::uint8_t>* covered[2] = {nullptr, nullptr};
    std::vector<PixelSurface> surface[2];
    int layers = 1;

    HeightField(const GBufferSamples& gbuffer, const ScreenProjection& p, float biasPixels, const DeepScreen* deep)
        : width(gbuffer.width), height(gbuffer.height), band(deep ? deep->guardBand : 0),
          fieldWidth(gbuffer.width + 2 * band), projection(p),
          extent(1.0f + 2.0f * float(band) / float(gbuffer.width), 1.0f + 2.0f * float(band) / float(gbuffer.height)) {
        // Pixel size in scene units at depth 1 (perspective) or anywhere (ortho).
        const float footprint = 2.0f / (std::abs(p.scale.y) * float(height));
        const GBufferSamples& first = deep ? deep->first : gbuffer;
        surface[0] = surfaces(first, p, footprint, biasPixels);
        covered[0] = &first.covered;
        if (deep && !deep->second.position.empty()) {
            surface[1] = surfaces(deep->second, p, footprint, biasPixels);
            covered[1] = &deep->second.covered;
            layers = 2;
        }
    }

    glm::vec2 toPixel(glm::vec3 q) const {
        const glm::vec2 ndc = projection.ortho ? projection.scale * glm::vec2(q) : projection.scale * glm::vec2(q) / -q.z;
        return (ndc * 0.5f + 0.5f) * glm::vec2(float(width), float(height));
    }
    // Pixel j's surface on the eye ray through q: its tangent plane, or its own depth (with
    // the bias its slant asks for) where that plane is nearly edge-on or lands far nearer
    // than it (or behind the camera).
    SurfaceAt surfaceAt(const PixelSurface& s, glm::vec3 q) const {
        const SurfaceAt own{s.depth, s.ownDepthBias};
        if (projection.ortho) {
            if (!(std::abs(s.n.z) > kEdgeOnCosine)) return own;
            const float depth = (s.n.x * q.x + s.n.y * q.y - s.c) / s.n.z;   // -z of the plane point above (q.x, q.y)
            return depth - s.depth > -kMaxPlaneRatio * s.depth ? SurfaceAt{depth, s.bias} : own;
        }
        const float denom = glm::dot(s.n, q);
        if (!(denom * denom > kEdgeOnCosine * kEdgeOnCosine * glm::dot(q, q))) return own;
        const float depth = -q.z * (s.c / denom);   // the plane meets the eye ray at (c / denom) q
        return depth > s.depth / kMaxPlaneRatio ? SurfaceAt{depth, s.bias} : own;
    }

    // The smallest depth by which a sample of the ray lies behind the surface it projects
    // to, beyond the bias; infinity when none does. `enough`: stop at an excess below it.
    float minExcess(glm::vec3 o, glm::vec3 d, float length, float enough) const {
        const float tMax = visibleLength(o, d, length);
        if (!(tMax > 0.0f)) return INFINITY;
        const glm::vec3 end = o + d * tMax;
        const float pixels = glm::length(toPixel(end) - toPixel(o));
        const int steps = std::clamp(int(std::ceil(pixels)), 1, kMaxSteps);
        // Equal steps on the screen: a fraction u of the way between the projected ends is
        // the fraction t = u wA / ((1 - u) wB + u wA) of the 3D segment (w = depth), so
        // every pixel the ray crosses gets about one sample.
        const float wA = projection.ortho ? 1.0f : -o.z, wB = projection.ortho ? 1.0f : -end.z;
        float best = INFINITY;
        for (int s = 1; s <= steps; ++s) {
            const float u = float(s) / float(steps);
            const glm::vec3 q = o + d * (tMax * (u * wA / ((1.0f - u) * wB + u * wA)));
            const glm::vec2 f = toPixel(q) + float(band);   // in the field, band included
            if (!(f.x >= 0.0f && f.y >= 0.0f && f.x < float(fieldWidth) && f.y < float(height + 2 * band))) break;
            const std::size_t j = std::size_t(int(f.y)) * std::size_t(fieldWidth) + std::size_t(int(f.x));
            for (int layer = 0; layer < layers; ++layer) {
                if (!(*covered[layer])[j]) continue;
                const SurfaceAt surf = surfaceAt(surface[layer][j], q);
                const float excess = -q.z - surf.depth;
                if (excess > surf.bias && excess < best) best = excess;
            }
            if (best < enough) break;
        }
        return best;
    }

    // How far along o + t d (t <= length) the ray stays inside the view: in front of the
    // camera and within the field's four sides (the image's, or the guard band's). Past that
    // the G-buffer holds nothing.
    float visibleLength(glm::vec3 o, glm::vec3 d, float length) const {
        float t = length;
        // Inside a side when f(t) = side * scale * xy + (perspective: z, ortho: -1) <= 0,
        // which is linear in t: leaving where it crosses 0 going up.
        const auto clip = [&](float f0, float slope) {
            if (slope > 0.0f) t = std::min(t, -f0 / slope);
        };
        for (int axis = 0; axis < 2; ++axis)
            for (float side : {1.0f, -1.0f}) {
                const float k = side * projection.scale[axis] / extent[axis];
                if (projection.ortho) clip(k * o[axis] - 1.0f, k * d[axis]);
                else clip(k * o[axis] + o.z, k * d[axis] + d.z);
            }
        if (!projection.ortho) {
            // A point at -z <= 0 projects nowhere: stop just in front of the camera.
            const float minDepth = 1e-3f * -o.z;
            clip(o.z + minDepth, d.z);
        }
        return t;
    }
};

void validate(const GBufferSamples& g, const ScreenProjection& p, const ScreenSpaceLimitOptions& o, const DeepScreen* deep) {
    g.validate();
    const char* where = "computeScreenSpaceLimit";
    if (deep) {
        const int w = g.width + 2 * deep->guardBand, h = g.height + 2 * deep->guardBand;
        deep->first.validate();
        if (deep->guardBand < 0 || deep->first.width != w || deep->first.height != h)
            throw Error(where, "the deep screen's first layer is not the image's size with its guard band");
        if (!deep->second.position.empty()) {
            deep->second.validate();
            if (deep->second.width != w || deep->second.height != h)
                throw Error(where, "the deep screen's second layer is not the size of its first");
        }
    }
    if (!(std::isfinite(o.radius) && o.radius > 0.0f)) throw Error(where, "radius must be finite and > 0");
    for (float t : o.thicknesses)
        if (!(std::isfinite(t) && t > 0.0f)) throw Error(where, "every thickness must be finite and > 0 (infinity is always computed)");
    if (!o.raysPerPixel.empty() && o.raysPerPixel.size() != g.position.size())
        throw Error(where, "raysPerPixel has " + std::to_string(o.raysPerPixel.size()) + " entries, the G-buffer " +
                               std::to_string(g.position.size()) + " pixels");
    if (o.raysPerPixel.empty() && o.rays < 1) throw Error(where, "rays must be >= 1");
    if (o.maxRays < 0) throw Error(where, "maxRays must be >= 0");
    if (!(std::isfinite(o.biasPixels) && o.biasPixels >= 0.0f)) throw Error(where, "biasPixels must be finite and >= 0");
    if (!(std::isfinite(p.scale.x) && std::isfinite(p.scale.y) && p.scale.x != 0.0f && p.scale.y != 0.0f))
        throw Error(where, "projection scale must be finite and nonzero");
}

Hash128 cacheKey(const GBufferSamples& g, const ScreenProjection& p, const ScreenSpaceLimitOptions& o, const DeepScreen* deep) {
    Hasher h;
    if (deep) {
        // What a deep screen adds; without one the key is what it always was.
        h.value(std::int32_t(deep->guardBand));
        for (const GBufferSamples* layer : {&deep->first, &deep->second}) {
            h.value(std::uint64_t(layer->position.size()));
            h.bytes(layer->position.data(), layer->position.size() * sizeof(glm::vec3));
            h.bytes(layer->normal.data(), layer->normal.size() * sizeof(glm::vec3));
            h.bytes(layer->covered.data(), layer->covered.size());
        }
    }
    h.value(kAlgorithmVersion);
    h.value(g.width);
    h.value(g.height);
    h.bytes(g.position.data(), g.position.size() * sizeof(glm::vec3));
    h.bytes(g.normal.data(), g.normal.size() * sizeof(glm::vec3));
    h.bytes(g.covered.data(), g.covered.size());
    h.value(p.scale);
    h.value(std::uint8_t(p.ortho));
    h.value(o.radius);
    h.value(std::uint64_t(o.thicknesses.size()));
    h.bytes(o.thicknesses.data(), o.thicknesses.size() * sizeof(float));
    h.value(std::uint64_t(o.raysPerPixel.size()));
    h.bytes(o.raysPerPixel.data(), o.raysPerPixel.size_bytes());
    h.value(o.raysPerPixel.empty() ? o.rays : 0);
    h.value(o.maxRays);
    h.value(o.biasPixels);
    h.value(o.originOffset);
    h.value(o.seed);
    return h.finish();
}

struct CacheHeader {
    char magic[8];
    std::uint32_t width, height, thicknesses, reserved;
    Hash128 key;
};

std::filesystem::path cachePath(const std::filesystem::path& dir, const Hash128& key) {
    return dir / ("ssl-" + key.hex() + ".rtgissl");
}

Hash128 checksum(const unsigned char* bytes, std::size_t size) {
    Hasher h;
    h.bytes(bytes, size);
    return h.finish();
}

bool loadCache(const std::filesystem::path& file, const Hash128& key, int width, int height, std::size_t thicknesses,
               ScreenSpaceLimit& out) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return false;
    const std::vector<unsigned char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::size_t n = std::size_t(width) * std::size_t(height);
    const std::size_t body = (thicknesses + 1) * n * sizeof(float);
    CacheHeader h{};
    const auto reject = [&](const char* why) {
        logWarning("screen-space limit cache " + file.string() + ": " + why + "; recomputing");
        return false;
    };
    if (bytes.size() != sizeof h + body + sizeof(Hash128)) return reject("wrong size");
    std::memcpy(&h, bytes.data(), sizeof h);
    if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) return reject("not a screen-space limit file");
    if (h.width != std::uint32_t(width) || h.height != std::uint32_t(height) || h.thicknesses != thicknesses || !(h.key == key))
        return reject("made for other inputs");
    Hash128 stored;
    std::memcpy(&stored, bytes.data() + sizeof h + body, sizeof stored);
    if (!(checksum(bytes.data(), sizeof h + body) == stored)) return reject("checksum mismatch");
    const unsigned char* at = bytes.data() + sizeof h;
    auto read = [&](std::vector<float>& v) {
        v.resize(n);
        std::memcpy(v.data(), at, n * sizeof(float));
        at += n * sizeof(float);
        for (float x : v)
            if (!(x >= 0.0f && x <= 1.0f)) return false;
        return true;
    };
    out.finite.resize(thicknesses);
    if (!read(out.infinite)) return reject("value out of [0, 1]");
    for (auto& f : out.finite)
        if (!read(f)) return reject("value out of [0, 1]");
    out.fromCache = true;
    return true;
}

void storeCache(const std::filesystem::path& file, const ScreenSpaceLimit& r) {
    CacheHeader h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.width = std::uint32_t(r.width);
    h.height = std::uint32_t(r.height);
    h.thicknesses = std::uint32_t(r.finite.size());
    h.key = r.key;
    std::vector<unsigned char> bytes(sizeof h);
    std::memcpy(bytes.data(), &h, sizeof h);
    auto append = [&](const std::vector<float>& v) {
        const auto* p = reinterpret_cast<const unsigned char*>(v.data());
        bytes.insert(bytes.end(), p, p + v.size() * sizeof(float));
    };
    append(r.infinite);
    for (const auto& f : r.finite) append(f);
    const Hash128 sum = checksum(bytes.data(), bytes.size());
    const auto* s = reinterpret_cast<const unsigned char*>(&sum);
    bytes.insert(bytes.end(), s, s + sizeof sum);
    std::filesystem::create_directories(file.parent_path());
    const std::filesystem::path tmp = file.string() + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
        if (!out) throw Error(tmp.string(), "cannot write the screen-space limit cache");
    }
    std::filesystem::rename(tmp, file);
}

} // namespace

ScreenSpaceLimit computeScreenSpaceLimit(const GBufferSamples& g, const ScreenProjection& projection,
                                         const ScreenSpaceLimitOptions& o, const DeepScreen* deep) {
    const auto start = std::chrono::steady_clock::now();
    validate(g, projection, o, deep);
    ScreenSpaceLimit r;
    r.width = g.width;
    r.height = g.height;
    r.key = cacheKey(g, projection, o, deep);
    const std::size_t n = g.position.size(), k = o.thicknesses.size();
    const auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    std::filesystem::path file;
    if (!o.cacheDir.empty()) {
        file = cachePath(o.cacheDir, r.key);
        if (loadCache(file, r.key, g.width, g.height, k, r)) {
            r.seconds = seconds();
            return r;
        }
    }
    r.infinite.assign(n, 0.0f);
    r.finite.assign(k, std::vector<float>(n, 0.0f));
    const HeightField field(g, projection, o.biasPixels, deep);
    const float thinnest = k ? *std::min_element(o.thicknesses.begin(), o.thicknesses.end()) : INFINITY;
    // Any excess occludes the infinite layer; below the thinnest T it occludes every layer.
    const float enough = k ? thinnest : std::numeric_limits<float>::max();
    parallelFor(std::size_t(g.height), [&](std::size_t y) {
        std::vector<std::uint32_t> hits(k);
        for (std::size_t x = 0; x < std::size_t(g.width); ++x) {
            const std::size_t i = y * std::size_t(g.width) + x;
            if (!g.covered[i]) continue;
            std::uint32_t rays = o.raysPerPixel.empty() ? std::uint32_t(o.rays) : o.raysPerPixel[i];
            if (o.maxRays > 0) rays = std::min(rays, std::uint32_t(o.maxRays));
            std::optional<PixelRays> px;
            if (rays == 0 || !preparePixel(g.position[i], g.normal[i], o.radius, o.originOffset, pixelSeed(o.seed, i), px))
                continue;
            std::uint32_t hitsInfinite = 0;
            std::fill(hits.begin(), hits.end(), 0u);
            for (std::uint32_t ray = 0; ray < rays; ++ray) {
                const float e = field.minExcess(px->origin, px->direction(ray), px->tfar, enough);
                if (!std::isfinite(e)) continue;
                ++hitsInfinite;
                for (std::size_t t = 0; t < k; ++t) hits[t] += e < o.thicknesses[t];
            }
            r.infinite[i] = float(hitsInfinite) / float(rays);
            for (std::size_t t = 0; t < k; ++t) r.finite[t][i] = float(hits[t]) / float(rays);
        }
    });
    r.seconds = seconds();
    if (!file.empty()) {
        try {
            storeCache(file, r);
        } catch (const std::exception& e) {
            logWarning(std::string("screen-space limit: result not cached: ") + e.what());
        }
    }
    return r;
}

} // namespace rtgi::reference
