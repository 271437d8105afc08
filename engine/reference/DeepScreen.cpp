#include "reference/DeepScreen.h"

#include <cmath>
#include <optional>
#include <string>

#include "core/Error.h"
#include "core/ParallelFor.h"
#include "reference/ScreenSpaceLimit.h"

namespace rtgi::reference {
namespace {

// The eye ray through a pixel centre, parametrised so that t is the depth (-z).
struct EyeRay {
    glm::vec3 origin, dir;
};

EyeRay eyeRay(const ScreenProjection& p, float x, float y, int width, int height) {
    const glm::vec2 ndc(2.0f * x / float(width) - 1.0f, 2.0f * y / float(height) - 1.0f);
    if (p.ortho) return {glm::vec3(ndc / p.scale, 0.0f), glm::vec3(0.0f, 0.0f, -1.0f)};
    return {glm::vec3(0.0f), glm::vec3(ndc / p.scale, -1.0f)};
}

// The nearest front face along the ray at depth >= tnear (a back face is stepped through,
// as culling drops it), with its normal towards the camera.
std::optional<ReferenceScene::Hit> nearestFrontFace(const ReferenceScene& scene, const EyeRay& r, float tnear) {
    for (int passes = 0; passes < 64; ++passes) {
        const auto hit = scene.intersect(r.origin, r.dir, tnear, INFINITY);
        if (!hit) return std::nullopt;
        if (glm::dot(hit->normal, r.dir) < 0.0f) return hit;
        tnear = std::nextafter(hit->t, INFINITY) * (1.0f + 1e-6f);
    }
    return std::nullopt;   // a stack of back faces deeper than any scene has: nothing
}

void store(GBufferSamples& g, std::size_t i, const EyeRay& r, const ReferenceScene::Hit& hit) {
    g.position[i] = r.origin + r.dir * hit.t;
    g.normal[i] = hit.normal;
    g.covered[i] = 1;
}

GBufferSamples emptyLike(int width, int height) {
    GBufferSamples g;
    g.width = width, g.height = height;
    const std::size_t n = std::size_t(width) * std::size_t(height);
    g.position.assign(n, glm::vec3(0.0f));
    g.normal.assign(n, glm::vec3(0.0f));
    g.covered.assign(n, 0);
    return g;
}

} // namespace

DeepScreen castDeepScreen(const ReferenceScene& scene, const GBufferSamples& image, const ScreenProjection& p,
                          const DeepScreenOptions& o) {
    image.validate();
    const char* where = "castDeepScreen";
    if (o.guardBand < 0 || o.guardBand > 4096) throw Error(where, "guardBand must be 0 to 4096 pixels");
    if (!(std::isfinite(o.minSeparation) && o.minSeparation >= 0.0f)) throw Error(where, "minSeparation must be finite and >= 0");
    DeepScreen d;
    d.guardBand = o.guardBand;
    const int b = o.guardBand, w = image.width + 2 * b, h = image.height + 2 * b;
    d.first = emptyLike(w, h);
    if (o.secondLayer) d.second = emptyLike(w, h);
    parallelFor(std::size_t(h), [&](std::size_t yy) {
        for (int xx = 0; xx < w; ++xx) {
            const int x = xx - b, y = int(yy) - b;
            const std::size_t i = yy * std::size_t(w) + std::size_t(xx);
            const EyeRay r = eyeRay(p, float(x) + 0.5f, float(y) + 0.5f, image.width, image.height);
            float depth = 0.0f;
            if (x >= 0 && y >= 0 && x < image.width && y < image.height) {
                const std::size_t j = std::size_t(y) * std::size_t(image.width) + std::size_t(x);
                if (!image.covered[j]) continue;
                d.first.position[i] = image.position[j];
                d.first.normal[i] = image.normal[j];
                d.first.covered[i] = 1;
                depth = -image.position[j].z;
            } else {
                const auto hit = nearestFrontFace(scene, r, 0.0f);
                if (!hit) continue;
                store(d.first, i, r, *hit);
                depth = -d.first.position[i].z;
            }
            if (!o.secondLayer) continue;
            // t is the depth along these rays, from the eye (perspective) or the image plane (ortho).
            if (const auto hit = nearestFrontFace(scene, r, depth + o.minSeparation)) store(d.second, i, r, *hit);
        }
    });
    return d;
}

} // namespace rtgi::reference
