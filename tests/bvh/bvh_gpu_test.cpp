// The BVH walked on the GPU (shaders/include/bvh.glsl through shaders/bvh_trace.comp, on the
// GL backend's storage buffers and compute): the same answers as Embree and as the CPU walk
// of the same layout (engine/bvh/BvhTraversal.h), on 10^5 random rays in Sponza and on
// instances that are moved, turned and scaled.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <set>

#include "BuiltinBackends.h"
#include "BvhChecks.h"
#include "TestData.h"
#include "bvh/BvhScene.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "model/ModelFactory.h"
#include "render/BackendRegistry.h"
#include "render/CRenderContext.h"
#include "render/CShaderSource.h"
#include "scene/MeshData.h"

#include <glm/gtc/matrix_transform.hpp>

namespace rtgi::bvh::test {
namespace {
using namespace render;

// bvh_trace.comp's TraceRay and TraceResult (std430).
struct GpuRay {
    glm::vec4 originNear, dirFar;
};
struct GpuResult {
    std::uint32_t occluded, hit;
    float t;
    std::uint32_t triangle, instance, pad[3];
};
static_assert(sizeof(GpuRay) == 32 && sizeof(GpuResult) == 32);

// Slots of shaders/include/slots.glsl.
constexpr std::uint32_t kNodesSlot = 0, kTrianglesSlot = 1, kTopNodesSlot = 2, kInstancesSlot = 3, kRaysSlot = 4,
                        kResultsSlot = 5;

class GpuTracer {
public:
    GpuTracer() {
        registerBuiltinBackends();
        try {
            backend_ = createBackend("gl", {.width = 8, .height = 8});
        } catch (const Error& e) {
            skipReason = std::string("GL unavailable here: ") + e.what();
            return;
        }
        program_ = dev().createProgram(loadComputeSource(CResourceManager(), "bvh_trace.comp"));
        pipeline_ = dev().createComputePipeline({.program = program_, .label = "bvh_trace"});
    }
    explicit operator bool() const { return backend_.device != nullptr; }
    CRenderDevice& dev() { return *backend_.device; }

    template <class T>
    BufferHandle upload(const std::vector<T>& v, const char* label) {
        // A storage buffer holds at least one element: an empty array binds a 16-byte one.
        const std::size_t bytes = std::max<std::size_t>(v.size() * sizeof(T), 16);
        std::vector<std::byte> data(bytes);
        if (!v.empty()) std::memcpy(data.data(), v.data(), v.size() * sizeof(T));
        return dev().createBuffer({.size = bytes, .bind = Bind::Storage, .initialData = data.data(), .label = label});
    }

    std::vector<GpuResult> trace(const BvhScene& scene, const std::vector<Ray>& rays) {
        std::vector<GpuRay> in;
        for (const Ray& r : rays) in.push_back({glm::vec4(r.origin, r.tnear), glm::vec4(r.dir, r.tfar)});
        const BufferHandle buffers[] = {upload(scene.nodes(), "bvh.nodes"), upload(scene.triangles(), "bvh.triangles"),
                                        upload(scene.topNodes(), "bvh.topNodes"), upload(scene.instances(), "bvh.instances"),
                                        upload(in, "trace.rays"),
                                        dev().createBuffer({.size = rays.size() * sizeof(GpuResult), .bind = Bind::Storage})};
        CRenderContext& ctx = dev().context();
        ctx.setComputePipeline(pipeline_);
        const std::uint32_t slots[] = {kNodesSlot, kTrianglesSlot, kTopNodesSlot, kInstancesSlot, kRaysSlot, kResultsSlot};
        for (int i = 0; i < 6; ++i) ctx.setStorageBuffer(slots[i], buffers[i]);
        ctx.dispatch(std::uint32_t((rays.size() + 63) / 64));
        std::vector<std::byte> bytes;
        EXPECT_TRUE(ctx.readBuffer(buffers[5], bytes));
        std::vector<GpuResult> out(rays.size());
        std::memcpy(out.data(), bytes.data(), std::min(bytes.size(), out.size() * sizeof(GpuResult)));
        for (int i = 0; i < 6; ++i) ctx.setStorageBuffer(slots[i], {});
        for (BufferHandle b : buffers) dev().destroyBuffer(b);
        EXPECT_EQ(dev().validation().count(), 0u);
        return out;
    }

    std::string skipReason;

private:
    BackendInstance backend_;
    ProgramHandle program_;
    ComputePipelineHandle pipeline_;
};

#define RTGI_REQUIRE_TRACER(t) \
    if (!(t)) RTGI_SKIP_MISSING() << (t).skipReason

// What the GPU said against Embree and against the CPU walk of the same scene.
struct GpuAgreement {
    std::size_t rays = 0, hits = 0;
    std::size_t occludedVsEmbree = 0, hitMissVsEmbree = 0, tVsEmbree = 0;
    std::size_t occludedVsCpu = 0, hitMissVsCpu = 0, tVsCpu = 0, otherTriangleThanCpu = 0;
};

std::ostream& operator<<(std::ostream& os, const GpuAgreement& a) {
    return os << a.rays << " rays, " << a.hits << " hits; against Embree: " << a.occludedVsEmbree << " occluded, "
              << a.hitMissVsEmbree << " hit/miss, " << a.tVsEmbree << " t differ; against the CPU walk: " << a.occludedVsCpu
              << " occluded, " << a.hitMissVsCpu << " hit/miss, " << a.tVsCpu << " t differ, " << a.otherTriangleThanCpu
              << " other triangles";
}

bool sameT(float a, float b) { return std::abs(a - b) <= 1e-4f * std::max(1.0f, std::abs(b)); }

GpuAgreement agreement(const std::vector<GpuResult>& gpu, const BvhScene& scene, const reference::ReferenceScene& embree,
                       const std::vector<Ray>& rays) {
    GpuAgreement a;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const Ray& r = rays[i];
        const GpuResult& g = gpu[i];
        ++a.rays;
        a.hits += g.hit;
        a.occludedVsEmbree += (g.occluded != 0) != embree.occluded(r.origin, r.dir, r.tnear, r.tfar);
        const auto e = embree.intersect(r.origin, r.dir, r.tnear, r.tfar);
        a.hitMissVsEmbree += (g.hit != 0) != e.has_value();
        if (g.hit && e) a.tVsEmbree += !sameT(g.t, e->t);
        a.occludedVsCpu += (g.occluded != 0) != occluded(scene.view(), r.origin, r.dir, r.tnear, r.tfar);
        const auto c = intersect(scene.view(), r.origin, r.dir, r.tnear, r.tfar);
        a.hitMissVsCpu += (g.hit != 0) != c.has_value();
        if (g.hit && c) {
            a.tVsCpu += !sameT(g.t, c->t);
            a.otherTriangleThanCpu += g.triangle != c->triangle || g.instance != c->instance;
        }
    }
    return a;
}

// minHits: what a ray set hits at least, so that agreeing on misses alone cannot pass.
void expectAgreement(const GpuAgreement& a, std::size_t minHits) {
    EXPECT_GE(a.hits, minHits) << a;
    EXPECT_EQ(a.occludedVsEmbree, 0u) << a;
    EXPECT_EQ(a.hitMissVsEmbree, 0u) << a;
    EXPECT_EQ(a.tVsEmbree, 0u) << a;
    EXPECT_EQ(a.occludedVsCpu, 0u) << a;
    EXPECT_EQ(a.hitMissVsCpu, 0u) << a;
    EXPECT_EQ(a.tVsCpu, 0u) << a;
    // The same t on another triangle: a ray through an edge two triangles share, where the
    // two sides round their products in another order.
    EXPECT_LE(a.otherTriangleThanCpu, a.rays / 1000) << a;
}

TEST(BvhGpu, WalkOnTheGpuAgreesWithEmbreeAndTheCpuOn100000SponzaRays) {
    RTGI_REQUIRE_SCENE(path, "sponza/sponza.obj");
    GpuTracer tracer;
    RTGI_REQUIRE_TRACER(tracer);
    const RenderArrays arrays = loadModel(path).renderArrays();
    std::vector<glm::vec3> p;
    for (const Vertex& v : arrays.vertices) p.push_back(v.position);
    BvhScene scene;
    const std::uint32_t mesh = scene.addMesh(MeshBvh::build(p, arrays.indices, "sponza.obj"));
    const InstanceDesc one[] = {{mesh, glm::mat4(1.0f)}};
    scene.buildTopLevel(one);
    const reference::ReferenceScene embree(floats(p), arrays.indices);
    const Box box = rootBox(scene.nodes());
    const glm::vec3 margin = (box.max - box.min) * 0.05f;
    const std::vector<Ray> rays = randomRays(box.min + margin, box.max - margin, 100000, 77);
    const GpuAgreement a = agreement(tracer.trace(scene, rays), scene, embree, rays);
    std::cout << "[ bvh gpu  ] sponza: " << a << "\n";
    expectAgreement(a, rays.size() / 2);
}

// Three instances of two meshes, moved, turned and scaled (one mirrored): the GPU takes each
// ray into each instance's space as the CPU does, and hits what Embree hits in world space.
TEST(BvhGpu, InstancesAreTracedWhereTheirTransformsPutThem) {
    GpuTracer tracer;
    RTGI_REQUIRE_TRACER(tracer);
    const MeshData box = makeBox({1.0f, 2.0f, 0.5f}), sphere = makeSphere(0.8f, 24, 12);
    auto positions = [](const MeshData& m) {
        std::vector<glm::vec3> p;
        for (const auto& v : m.vertices) p.push_back(v.position);
        return p;
    };
    const std::vector<glm::vec3> boxP = positions(box), sphereP = positions(sphere);
    BvhScene scene;
    const std::uint32_t boxMesh = scene.addMesh(MeshBvh::build(boxP, box.indices, "box"));
    const std::uint32_t sphereMesh = scene.addMesh(MeshBvh::build(sphereP, sphere.indices, "sphere"));
    const glm::mat4 placed[] = {
        glm::translate(glm::mat4(1.0f), {-1.5f, 0.0f, 0.0f}) * glm::rotate(glm::mat4(1.0f), 0.6f, {0.0f, 1.0f, 0.0f}),
        glm::translate(glm::mat4(1.0f), {1.5f, 0.5f, -0.5f}) * glm::scale(glm::mat4(1.0f), {1.5f, 0.5f, 1.0f}),
        glm::translate(glm::mat4(1.0f), {0.0f, -1.0f, 1.5f}) * glm::scale(glm::mat4(1.0f), {-1.0f, 1.0f, 1.0f}),
    };
    const InstanceDesc instances[] = {{boxMesh, placed[0]}, {sphereMesh, placed[1]}, {boxMesh, placed[2]}};
    scene.buildTopLevel(instances);

    // The same three in world space, for Embree.
    std::vector<glm::vec3> world;
    std::vector<std::uint32_t> indices;
    for (const InstanceDesc& i : instances) {
        const auto& p = i.mesh == boxMesh ? boxP : sphereP;
        const auto& idx = i.mesh == boxMesh ? box.indices : sphere.indices;
        const std::uint32_t base = std::uint32_t(world.size());
        for (const glm::vec3& v : p) world.push_back(glm::vec3(i.objectToWorld * glm::vec4(v, 1.0f)));
        for (std::uint32_t k : idx) indices.push_back(base + k);
    }
    const reference::ReferenceScene embree(floats(world), indices);
    const std::vector<Ray> rays = randomRays({-2.5f, -2.0f, -1.5f}, {2.5f, 2.0f, 2.5f}, 20000, 5);
    const std::vector<GpuResult> gpu = tracer.trace(scene, rays);
    const GpuAgreement a = agreement(gpu, scene, embree, rays);
    std::cout << "[ bvh gpu  ] instances: " << a << "\n";
    expectAgreement(a, rays.size() / 10);
    // Every instance is hit by some ray: none was left out or put somewhere else.
    std::set<std::uint32_t> instancesHit;
    for (const GpuResult& g : gpu)
        if (g.hit) instancesHit.insert(g.instance);
    EXPECT_EQ(instancesHit.size(), 3u);
}

} // namespace
} // namespace rtgi::bvh::test
