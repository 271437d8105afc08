#include "reference/EmbreeScene.h"

#include <cmath>
#include <cstring>
#include <string>

#include "core/Error.h"
#include "core/Log.h"

namespace rtgi::reference {
namespace {

void onEmbreeError(void*, RTCError code, const char* message) {
    logWarning(std::string("embree error ") + std::to_string(int(code)) + ": " + (message ? message : ""));
}

void check(RTCDevice device, const char* what) {
    const RTCError e = rtcGetDeviceError(device);
    if (e != RTC_ERROR_NONE) throw Error("ReferenceScene", std::string(what) + " failed (embree error " + std::to_string(int(e)) + ")");
}

} // namespace

ReferenceScene::Impl::~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
}

std::uint32_t ReferenceScene::Impl::occluded16(glm::vec3 origin, const glm::vec3* dirs, int count,
                                               float tnear, float tfar) const {
    alignas(64) int valid[16];
    alignas(64) RTCRay16 ray;
    for (int i = 0; i < 16; ++i) {
        const bool on = i < count;
        valid[i] = on ? -1 : 0;
        const glm::vec3 d = on ? dirs[i] : glm::vec3(0.0f, 0.0f, 1.0f);
        ray.org_x[i] = origin.x;
        ray.org_y[i] = origin.y;
        ray.org_z[i] = origin.z;
        ray.dir_x[i] = d.x;
        ray.dir_y[i] = d.y;
        ray.dir_z[i] = d.z;
        ray.tnear[i] = tnear;
        ray.tfar[i] = tfar;
        ray.time[i] = 0.0f;
        ray.mask[i] = 0xffffffffu;
        ray.id[i] = unsigned(i);
        ray.flags[i] = 0;
    }
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    // Rays of one pixel share an origin but spread over the hemisphere.
    context.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
    rtcOccluded16(valid, scene, &context, &ray);
    std::uint32_t hits = 0;
    for (int i = 0; i < count; ++i)
        if (ray.tfar[i] == -INFINITY) hits |= 1u << i; // Embree marks an occluded ray so
    return hits;
}

ReferenceScene::ReferenceScene(std::span<const float> positions, std::span<const std::uint32_t> indices)
    : impl_(std::make_unique<Impl>()) {
    if (positions.size() % 3 != 0)
        throw Error("ReferenceScene", "position array has " + std::to_string(positions.size()) + " floats, not a multiple of 3");
    if (indices.size() % 3 != 0)
        throw Error("ReferenceScene", "index array has " + std::to_string(indices.size()) + " entries, not a multiple of 3");
    const std::size_t vertexCount = positions.size() / 3, triangleCount = indices.size() / 3;
    if (triangleCount > 0xffffffffu || vertexCount > 0xffffffffu) throw Error("ReferenceScene", "too many triangles or vertices for Embree");
    for (std::size_t i = 0; i < positions.size(); ++i)
        if (!std::isfinite(positions[i])) throw Error("ReferenceScene", "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertexCount)
            throw Error("ReferenceScene", "triangle " + std::to_string(i / 3) + " uses vertex " + std::to_string(indices[i]) + " of " + std::to_string(vertexCount));
        const glm::vec3 p(positions[3 * indices[i]], positions[3 * indices[i] + 1], positions[3 * indices[i] + 2]);
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    Impl& m = *impl_;
    m.triangles = triangleCount;
    m.vertices = vertexCount;
    if (triangleCount > 0) {
        m.lo = lo;
        m.hi = hi;
    }
    Hasher h;
    h.value(std::uint64_t(vertexCount));
    h.value(std::uint64_t(triangleCount));
    h.bytes(positions.data(), positions.size_bytes());
    h.bytes(indices.data(), indices.size_bytes());
    m.hash = h.finish();

    m.device = rtcNewDevice(nullptr);
    if (!m.device) throw Error("ReferenceScene", "rtcNewDevice failed (embree error " + std::to_string(int(rtcGetDeviceError(nullptr))) + ")");
    rtcSetDeviceErrorFunction(m.device, onEmbreeError, nullptr);
    m.scene = rtcNewScene(m.device);
    check(m.device, "rtcNewScene");
    // Ground truth before speed: robust traversal does not trade watertightness for
    // speed, and a high-quality BVH is worth its build time over millions of rays.
    rtcSetSceneFlags(m.scene, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(m.scene, RTC_BUILD_QUALITY_HIGH);
    if (triangleCount > 0) {
        RTCGeometry g = rtcNewGeometry(m.device, RTC_GEOMETRY_TYPE_TRIANGLE);
        check(m.device, "rtcNewGeometry");
        // Copies (rtcSetNewGeometryBuffer pads as Embree requires): the caller's arrays
        // need not outlive the scene.
        auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertexCount));
        auto* t = static_cast<std::uint32_t*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), triangleCount));
        if (!v || !t) {
            rtcReleaseGeometry(g);
            check(m.device, "rtcSetNewGeometryBuffer");
            throw Error("ReferenceScene", "rtcSetNewGeometryBuffer returned no memory");
        }
        std::memcpy(v, positions.data(), positions.size_bytes());
        std::memcpy(t, indices.data(), indices.size_bytes());
        rtcCommitGeometry(g);
        rtcAttachGeometry(m.scene, g);
        rtcReleaseGeometry(g);
        check(m.device, "building the geometry");
    }
    rtcCommitScene(m.scene);
    check(m.device, "rtcCommitScene");
}

ReferenceScene::~ReferenceScene() = default;
ReferenceScene::ReferenceScene(ReferenceScene&&) noexcept = default;
ReferenceScene& ReferenceScene::operator=(ReferenceScene&&) noexcept = default;

std::size_t ReferenceScene::triangleCount() const { return impl_->triangles; }
std::size_t ReferenceScene::vertexCount() const { return impl_->vertices; }
glm::vec3 ReferenceScene::boundsMin() const { return impl_->lo; }
glm::vec3 ReferenceScene::boundsMax() const { return impl_->hi; }
Hash128 ReferenceScene::geometryHash() const { return impl_->hash; }

bool ReferenceScene::occluded(glm::vec3 origin, glm::vec3 dir, float tnear, float tfar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRay ray{};
    ray.org_x = origin.x;
    ray.org_y = origin.y;
    ray.org_z = origin.z;
    ray.dir_x = dir.x;
    ray.dir_y = dir.y;
    ray.dir_z = dir.z;
    ray.tnear = tnear;
    ray.tfar = tfar;
    ray.mask = 0xffffffffu;
    rtcOccluded1(impl_->scene, &context, &ray);
    return ray.tfar == -INFINITY;
}

std::optional<ReferenceScene::Hit> ReferenceScene::intersect(glm::vec3 origin, glm::vec3 dir, float tnear,
                                                             float tfar) const {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    RTCRayHit rh{};
    rh.ray.org_x = origin.x;
    rh.ray.org_y = origin.y;
    rh.ray.org_z = origin.z;
    rh.ray.dir_x = dir.x;
    rh.ray.dir_y = dir.y;
    rh.ray.dir_z = dir.z;
    rh.ray.tnear = tnear;
    rh.ray.tfar = tfar;
    rh.ray.mask = 0xffffffffu;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(impl_->scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;
    // Embree's unnormalised Ng is (v1-v0) x (v2-v0) (tests/reference pins the sign).
    const glm::vec3 ng(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
    const float len = glm::length(ng);
    if (!(len > 0.0f) || !std::isfinite(len)) return std::nullopt;
    return Hit{rh.ray.tfar, rh.hit.primID, ng / len};
}

} // namespace rtgi::reference
