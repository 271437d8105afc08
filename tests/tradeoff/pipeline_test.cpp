// The G-buffer -> reference pipeline sees what the GPU rendered: on an open plane the
// reference AO is 0 and SSAO is close to it; in a box corner both call the corner occluded.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "BuiltinBackends.h"
#include "TestRenderer.h"
#include "TestData.h"
#include "ViewReference.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "reference/Metrics.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"

namespace rtgi::tradeoff {
namespace {

// The engine's offscreen renderer at 96 x 96 with GL error checks on, as the tool renders.
struct Rig : test::TestRenderer {
    Rig() : TestRenderer("gl", 96, 96, true) {
        if (renderer) renderer->camera().setPerspective(glm::radians(60.0f), 0.05f, 100.0f);
    }
};

reference::ReferenceOptions refOptions(float radius) {
    reference::ReferenceOptions o;
    o.radius = radius;
    o.minRays = 128;
    o.maxRays = 512;
    o.targetStdError = 0.02f;
    return o;
}

TEST(TradeoffPipeline, OpenPlaneHasNoReferenceOcclusionAndSsaoAgrees) {
    Rig rig;
    RTGI_REQUIRE_RENDERER(rig);
    rig->add(makePlane(40, 40, 1), {0, 0, 0});
    rig->camera().lookAt({0.5f, 3.0f, 4.0f}, {0, 0, 0});
    const float radius = 0.5f;
    rig->render({.method = ao::AOMethod::SSAO, .samples = 16, .radius = radius}, 0.0, 2);
    ViewReference v = computeViewReference(rig->device(), rig->ao(), rig->scene(), rig->camera(), int(rig->width()), int(rig->height()), refOptions(radius));
    ASSERT_GT(v.stats.covered, std::size_t(int(rig->width()) * int(rig->height()) / 2));
    EXPECT_EQ(v.stats.fallbackNormals, 0u);
    EXPECT_EQ(v.stats.depthMismatch, 0u);
    EXPECT_EQ(v.result.invalidPixels, 0u);
    // Every normal is the plane's, +y in world space, in eye space.
    const glm::vec3 up = glm::normalize(glm::vec3(rig->camera().view() * glm::vec4(0, 1, 0, 0)));
    float worstAo = 0, worstNormal = 1;
    for (std::size_t i = 0; i < v.samples.covered.size(); ++i) {
        if (!v.samples.covered[i]) continue;
        worstAo = std::max(worstAo, v.result.ao[i]);
        worstNormal = std::min(worstNormal, glm::dot(glm::normalize(v.samples.normal[i]), up));
        // The reconstructed position lies on the plane y = 0.
        const glm::vec3 world = glm::vec3(glm::inverse(rig->camera().view()) * glm::vec4(v.samples.position[i], 1.0f));
        ASSERT_NEAR(world.y, 0.0f, 1e-3f * glm::length(v.samples.position[i]));
    }
    EXPECT_EQ(worstAo, 0.0f);
    EXPECT_GT(worstNormal, 0.9999f);
    const std::vector<float> gpu = readOcclusion(rig->device(), rig->ao(), int(rig->width()), int(rig->height()));
    const reference::AoMetrics m = reference::compareAO(gpu, v.result.ao, v.samples.covered, int(rig->width()), int(rig->height()));
    EXPECT_LT(m.mae, 0.03) << "SSAO on an open plane";
    EXPECT_GT(m.psnrSrgbVisibility, 25.0);
    // Half resolution upsamples to the same size and stays close too.
    rig->render({.method = ao::AOMethod::SSAO, .samples = 16, .radius = radius, .halfResolution = true}, 0.0, 2);
    const std::vector<float> half = readOcclusion(rig->device(), rig->ao(), int(rig->width()), int(rig->height()));
    ASSERT_EQ(half.size(), gpu.size());
    EXPECT_LT(reference::compareAO(half, v.result.ao, v.samples.covered, int(rig->width()), int(rig->height())).mae, 0.03);
}

TEST(TradeoffPipeline, BoxCornerIsOccludedInBothTheReferenceAndSsao) {
    Rig rig;
    RTGI_REQUIRE_RENDERER(rig);
    // Three faces meeting at the origin: floor y = 0, walls x = 0 and z = 0, each 2 x 2.
    rig->add(makePlane(2, 2, 1), {1, 0, 1});
    rig->add(makePlane(2, 2, 1), {0, 1, 1}, glm::angleAxis(glm::radians(-90.0f), glm::vec3(0, 0, 1)));
    rig->add(makePlane(2, 2, 1), {1, 1, 0}, glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0)));
    rig->camera().lookAt({2.6f, 2.2f, 2.6f}, {0.3f, 0.3f, 0.3f});
    const float radius = 0.5f;
    rig->render({.method = ao::AOMethod::SSAO, .samples = 32, .radius = radius, .blur = true}, 0.0, 2);
    ViewReference v = computeViewReference(rig->device(), rig->ao(), rig->scene(), rig->camera(), int(rig->width()), int(rig->height()), refOptions(radius));
    const std::vector<float> gpu = readOcclusion(rig->device(), rig->ao(), int(rig->width()), int(rig->height()));
    const glm::mat4 inv = glm::inverse(rig->camera().view());
    double refNear = 0, gpuNear = 0, refOpen = 0, gpuOpen = 0;
    int nNear = 0, nOpen = 0;
    for (std::size_t i = 0; i < v.samples.covered.size(); ++i) {
        if (!v.samples.covered[i]) continue;
        const glm::vec3 p = glm::vec3(inv * glm::vec4(v.samples.position[i], 1.0f));
        // Distances to the three planes: the smallest is the surface the pixel is on.
        float d[3] = {std::abs(p.x), std::abs(p.y), std::abs(p.z)};
        std::sort(d, d + 3);
        if (d[1] < 0.1f * radius && d[2] < 1.5f) {   // within a tenth of a radius of an edge
            refNear += v.result.ao[i];
            gpuNear += gpu[i];
            ++nNear;
        } else if (d[1] > 1.2f * radius && d[2] < 1.8f) {   // beyond the radius of the other faces
            refOpen += v.result.ao[i];
            gpuOpen += gpu[i];
            ++nOpen;
        }
    }
    ASSERT_GT(nNear, 20);
    ASSERT_GT(nOpen, 100);
    refNear /= nNear, gpuNear /= nNear, refOpen /= nOpen, gpuOpen /= nOpen;
    EXPECT_GT(refNear, 0.25) << "reference at the edges";
    EXPECT_LT(refOpen, 0.005) << "reference away from the edges";
    EXPECT_GT(gpuNear, gpuOpen + 0.1) << "SSAO: edges darker than open floor";
    EXPECT_LT(gpuOpen, 0.05);
}

} // namespace
} // namespace rtgi::tradeoff
