#pragma once
// Ray-traced ground-truth ambient occlusion for a G-buffer the GPU rendered.
//
// Definition (the thesis's A(P,n) = 1/pi * integral V(w) max(w.n, 0) dw, restricted to
// the AO radius, and the protocol XeGTAO's reference uses): from each covered pixel's
// position P, cast cosine-weighted rays about its geometric normal n, each of length
// `radius`; a ray that hits any triangle counts 1. AO = occluded fraction, in [0,1]
// (0 = open, 1 = fully occluded); visibility = 1 - AO.
//
// Usage, from a GPU readback of eye-space position and normal (RGBA32F) and the model's
// triangles transformed to the same eye space:
//
//     using namespace rtgi::reference;
//     ReferenceScene scene(eyePositionsXYZ, indices);
//     GBufferSamples g = GBufferSamples::fromRGBA(w, h, positionRGBA, normalRGBA);
//     ReferenceOptions o;
//     o.radius = 2.0f;
//     o.cacheDir = "build/ao-cache";              // optional: reuse across runs
//     o.progress = [](float f) { std::printf("\r%3.0f%%", 100 * f); return true; };
//     ReferenceResult r = computeReferenceAO(scene, g, o);
//     if (r.status == ReferenceStatus::Cancelled) ...;   // progress returned false
//     // r.ao[y * w + x], same pixel order as the input
//
// Accuracy. Each pixel starts with minRays rays and adds batches of minRays until its
// standard error is below targetStdError or it has maxRays. The error estimate is the
// binomial one, sqrt(p(1-p)/N), with p = (hits+1)/(N+2) so that a pixel with no hits
// in its first batch is not declared exact. The sampler is scrambled Sobol (Sampler.h),
// whose actual error is below that iid estimate, so the reported stdError is an upper
// bound in practice. At p near 0.5 even 2048 rays give an estimate of about 0.011; the
// measured error there is lower (see tests/reference).
//
// Robustness. The ray origin is P + eps * n, eps = originOffset * max(1, |P|_inf), and
// rays also start at t = eps: enough to step off the surface P lies on at any distance
// from the origin (float spacing grows with |P|), small against any sensible radius.
// A covered pixel with a zero or non-finite normal or position is skipped (rays = 0) and
// counted in ReferenceResult::invalidPixels.
//
// Threads. Pixels are shared among `threads` workers (0 = parallelThreads(): the cores,
// or $RTGI_THREADS); the progress callback runs on the calling thread, about every 50 ms
// and once at the end.
// Results do not depend on the thread count: each pixel's seed is a hash of
// options.seed and the pixel index.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "reference/Hash.h"
#include "reference/ReferenceScene.h"

namespace rtgi::reference {

struct GBufferSamples {
    int width = 0, height = 0;
    std::vector<glm::vec3> position; // width*height, same space as the scene
    std::vector<glm::vec3> normal;   // geometric normal; need not be unit length
    std::vector<std::uint8_t> covered; // nonzero = a surface; 0 = background (skipped)

    // From RGBA float readbacks (4 floats a pixel). Without an explicit mask a pixel is
    // covered when its position's alpha is nonzero (write 1 there in the G-buffer pass and
    // clear to 0).
    static GBufferSamples fromRGBA(int width, int height, std::span<const float> positionRGBA,
                                   std::span<const float> normalRGBA,
                                   std::span<const std::uint8_t> covered = {});
    void validate() const; // throws rtgi::Error when the array sizes do not match
};

struct ReferenceOptions {
    float radius = 1.0f;          // ray length, in scene units
    int minRays = 256;            // first batch, and each later batch
    int maxRays = 2048;           // at most 65535 (rays are stored as uint16)
    float targetStdError = 0.005f;
    float originOffset = 1e-4f;   // relative: eps = originOffset * max(1, |P|_inf)
    std::uint64_t seed = 1;
    int threads = 0;              // 0 = parallelThreads(): the cores, or $RTGI_THREADS
    // Called with the fraction of covered pixels done; return false to cancel.
    std::function<bool(float)> progress;
    // Empty = no cache. Otherwise results are read from / written to this directory,
    // keyed by referenceCacheKey() (ReferenceCache.h).
    std::filesystem::path cacheDir;
};

enum class ReferenceStatus {
    Complete,  // every covered pixel has its value
    Cancelled, // progress returned false: pixels not reached have rays = 0; never cached
};

struct ReferenceResult {
    int width = 0, height = 0;
    std::vector<float> ao;              // occlusion in [0,1]; 0 where not covered
    std::vector<float> stdError;        // per-pixel estimate (see above); 0 where not covered
    std::vector<std::uint16_t> rays;    // rays cast; 0 = not covered, invalid or not reached
    ReferenceStatus status = ReferenceStatus::Complete;
    bool fromCache = false;
    std::uint64_t totalRays = 0;        // as computed (kept when read from the cache)
    std::size_t invalidPixels = 0;      // covered but with an unusable position or normal
    double seconds = 0.0;               // wall time of this call (load time on a cache hit)
    Hash128 key;                        // the cache key of these inputs
};

// Throws rtgi::Error on bad inputs (sizes, radius <= 0, ray counts out of range).
ReferenceResult computeReferenceAO(const ReferenceScene& scene, const GBufferSamples& gbuffer,
                                   const ReferenceOptions& options);

// AO at one point with exactly `rays` rays (no adaptivity, no threads), the same sampler
// and origin offset (kDefaultOriginOffset) as computeReferenceAO.
inline constexpr float kDefaultOriginOffset = 1e-4f;
float occlusionAt(const ReferenceScene& scene, glm::vec3 p, glm::vec3 n, float radius, int rays,
                  std::uint64_t seed);

} // namespace rtgi::reference
