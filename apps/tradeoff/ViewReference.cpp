#include "ViewReference.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <span>

#include "app/TextureReadback.h"
#include "core/Error.h"
#include "render/CRenderContext.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CMesh.h"

namespace rtgi::tradeoff {

namespace {

// One mesh's triangles, every vertex taken through view * world in double precision.
void appendMesh(EyeGeometry& g, std::span<const glm::vec3> positions, std::span<const std::uint32_t> indices,
                const glm::dmat4& modelView) {
    const auto base = std::uint32_t(g.xyz.size() / 3);
    for (const glm::vec3& v : positions) {
        const glm::dvec4 p = modelView * glm::dvec4(glm::dvec3(v), 1.0);
        g.xyz.push_back(float(p.x));
        g.xyz.push_back(float(p.y));
        g.xyz.push_back(float(p.z));
    }
    for (std::uint32_t i : indices) g.indices.push_back(base + i);
}

} // namespace

EyeGeometry gatherEyeGeometry(const CBasicSceneManager& scene, const glm::dmat4& view) {
    EyeGeometry g;
    std::vector<glm::vec3> positions;
    for (const DrawItem& item : scene.collect(Pass::Geometry)) {
        if (!item.entity || !item.entity->mesh) continue;
        const CMesh& mesh = *item.entity->mesh;
        positions.clear();
        for (const Vertex& v : mesh.cpuVertices()) positions.push_back(v.position);
        appendMesh(g, positions, mesh.cpuIndices(), view * glm::dmat4(item.world));
    }
    // MD2 entities at the pose the vertex shader draws them in at the scene's time.
    for (const DrawItem& item : scene.collectAnimated(Pass::Geometry)) {
        if (!item.entity || !item.entity->animated) continue;
        const CAnimatedMesh& mesh = *item.entity->animated;
        mesh.interpolatePositions(item.entity->animation.sample(scene.sceneTime()), positions);
        appendMesh(g, positions, mesh.cpuIndices(), view * glm::dmat4(item.world));
    }
    return g;
}

namespace {

// The reference counts pixel rows upwards, as clip space does; readbacks come top row first.
std::vector<float> readChannels(render::CRenderDevice& device, render::TextureHandle t, render::ReadFormat format,
                                const char* what) {
    const int channels = format == render::ReadFormat::R32F ? 1 : 4;
    FloatImage img;
    try {
        img = readFloatImage(device, t, channels);
    } catch (const Error&) {
    }
    if (img.pixels.empty()) throw Error("tradeoff", std::string("cannot read back ") + what);
    return flipRows(img.pixels, img.width, img.height, channels);
}

} // namespace

GBufferReadback readGBuffer(render::CRenderDevice& device, const ao::CAORenderer& renderer, const CCamera& camera,
                            int width, int height) {
    const auto tex = renderer.gbufferTextures();
    GBufferReadback r;
    r.width = width;
    r.height = height;
    r.depth = readChannels(device, tex.depth, render::ReadFormat::R32F, "the G-buffer depth");
    r.normal = readChannels(device, tex.normal, render::ReadFormat::RGBA32F, "the G-buffer normals");
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (r.depth.size() != n || r.normal.size() != 4 * n)
        throw Error("tradeoff", "G-buffer readback is not " + std::to_string(width) + "x" + std::to_string(height));
    const glm::mat4 proj = camera.projection(float(width) / float(height));
    r.ortho = camera.mode() == CCamera::Mode::Ortho;
    r.scale = glm::vec2(proj[0][0], proj[1][1]);
    return r;
}

reference::GBufferSamples gbufferSamples(const GBufferReadback& readback, const reference::ReferenceScene& scene,
                                         SampleStats* stats) {
    const int width = readback.width, height = readback.height;
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (readback.depth.size() != n || readback.normal.size() != 4 * n)
        throw Error("tradeoff", "G-buffer readback is not " + std::to_string(width) + "x" + std::to_string(height));
    const std::vector<float>& depth = readback.depth;
    const std::vector<float>& normal = readback.normal;
    const bool ortho = readback.ortho;
    const glm::vec2 scale = readback.scale;

    reference::GBufferSamples g;
    g.width = width;
    g.height = height;
    g.position.assign(n, glm::vec3(0.0f));
    g.normal.assign(n, glm::vec3(0.0f));
    g.covered.assign(n, 0);
    SampleStats s;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const std::size_t i = std::size_t(y) * std::size_t(width) + std::size_t(x);
            const float d = depth[i];
            if (!(d > 0.0f) || !std::isfinite(d)) continue;
            // aoparams.glsl reconstructPosition, at the pixel centre, in float.
            const glm::vec2 uv((float(x) + 0.5f) / float(width), (float(y) + 0.5f) / float(height));
            const glm::vec2 ndc = uv * 2.0f - 1.0f;
            const glm::vec2 xy = ortho ? ndc / scale : ndc * d / scale;
            const glm::vec3 p(xy, -d);
            ++s.covered;
            g.covered[i] = 1;
            g.position[i] = p;
            // The triangle the pixel centre sees: the first one at or beyond 99% of the
            // rasterised depth (so nothing the near plane clipped away is taken).
            const glm::vec3 origin = ortho ? glm::vec3(xy, 0.0f) : glm::vec3(0.0f);
            const glm::vec3 dir = ortho ? glm::vec3(0, 0, -1) : glm::vec3(ndc / scale, -1.0f);   // t = depth
            const auto hit = scene.intersect(origin, dir, 0.99f * d, INFINITY);
            glm::vec3 nrm;
            if (hit) {
                nrm = hit->normal;
                if (glm::dot(nrm, dir) > 0.0f) nrm = -nrm;   // the side the camera sees
                ++s.rayNormals;
                if (std::abs(hit->t - d) > 0.01f * d) ++s.depthMismatch;
            } else {
                nrm = glm::vec3(normal[4 * i], normal[4 * i + 1], normal[4 * i + 2]);
                ++s.fallbackNormals;
            }
            g.normal[i] = nrm;
        }
    if (stats) *stats = s;
    return g;
}

std::vector<float> readOcclusion(render::CRenderDevice& device, ao::CAORenderer& renderer, int width, int height) {
    const auto tex = renderer.fullResolutionOcclusion();
    const auto* rec = device.texture(tex);
    if (!rec) throw Error("tradeoff", "no occlusion buffer (AO method none?)");
    const int aw = int(rec->width), ah = int(rec->height);
    std::vector<float> a = readChannels(device, tex, render::ReadFormat::R32F, "the occlusion buffer");
    if (a.size() != std::size_t(aw) * std::size_t(ah)) throw Error("tradeoff", "occlusion readback has the wrong size");
    if (aw == width && ah == height) return a;
    std::vector<float> out(std::size_t(width) * std::size_t(height));
    auto at = [&](int x, int y) {
        return a[std::size_t(std::clamp(y, 0, ah - 1)) * std::size_t(aw) + std::size_t(std::clamp(x, 0, aw - 1))];
    };
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const float sx = (float(x) + 0.5f) / float(width) * float(aw) - 0.5f;
            const float sy = (float(y) + 0.5f) / float(height) * float(ah) - 0.5f;
            const int x0 = int(std::floor(sx)), y0 = int(std::floor(sy));
            const float fx = sx - float(x0), fy = sy - float(y0);
            const float top = at(x0, y0) * (1 - fx) + at(x0 + 1, y0) * fx;
            const float bottom = at(x0, y0 + 1) * (1 - fx) + at(x0 + 1, y0 + 1) * fx;
            out[std::size_t(y) * std::size_t(width) + std::size_t(x)] = top * (1 - fy) + bottom * fy;
        }
    return out;
}

reference::GBufferSamples gbufferSamples(render::CRenderDevice& device, const ao::CAORenderer& renderer,
                                         const CCamera& camera, int width, int height,
                                         const reference::ReferenceScene& scene, SampleStats* stats) {
    return gbufferSamples(readGBuffer(device, renderer, camera, width, height), scene, stats);
}

ViewReferenceInputs gatherViewReference(render::CRenderDevice& device, const ao::CAORenderer& renderer,
                                        const CBasicSceneManager& scene, const CCamera& camera, int width,
                                        int height) {
    ViewReferenceInputs in;
    in.geometry = gatherEyeGeometry(scene, camera.viewDouble());
    in.gbuffer = readGBuffer(device, renderer, camera, width, height);
    return in;
}

ViewReference computeViewReference(ViewReferenceInputs inputs, const reference::ReferenceOptions& options) {
    ViewReference v;
    v.geometry = std::move(inputs.geometry);
    const reference::ReferenceScene rs(v.geometry.xyz, v.geometry.indices);
    v.samples = gbufferSamples(inputs.gbuffer, rs, &v.stats);
    v.result = reference::computeReferenceAO(rs, v.samples, options);
    return v;
}

ViewReference computeViewReference(render::CRenderDevice& device, const ao::CAORenderer& renderer,
                                   const CBasicSceneManager& scene, const CCamera& camera, int width, int height,
                                   const reference::ReferenceOptions& options) {
    return computeViewReference(gatherViewReference(device, renderer, scene, camera, width, height), options);
}

} // namespace rtgi::tradeoff
