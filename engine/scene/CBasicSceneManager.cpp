#include "scene/CBasicSceneManager.h"

#include <algorithm>
#include <cstring>

#include "scene/CCamera.h"
#include "scene/CMesh.h"
#include "scene/CViewport.h"

namespace rtgi {
namespace {
// Uniform-buffer offsets must be multiples of GL_UNIFORM_BUFFER_OFFSET_ALIGNMENT; 256 is
// the largest any driver asks for, so one stride serves every backend.
constexpr std::size_t kObjectStride = 256;
static_assert(sizeof(ObjectConstants) <= kObjectStride);
} // namespace

CBasicSceneManager::CBasicSceneManager(render::CRenderDevice& device) : device_(device) {
    materialSampler_ = device_.createSampler({.mipFilter = render::MipFilter::Linear, .maxAnisotropy = 4,
                                              .label = "material"});
}

CBasicSceneManager::~CBasicSceneManager() {
    if (objects_) device_.destroyBuffer(objects_);
    if (materialSampler_) device_.destroySampler(materialSampler_);
}

void CBasicSceneManager::update(double sceneTime) {
    root_.update(sceneTime);
    for (auto& l : lights_)
        if (l.animator) l.animator(l, sceneTime);
}

FrameConstants CBasicSceneManager::frameConstants(const CCamera& camera, const CViewport& viewport, double sceneTime) const {
    FrameConstants f;
    f.view = camera.view();
    f.projection = camera.projection(viewport.aspect());
    f.viewProjection = f.projection * f.view;
    f.cameraPosition = glm::vec4(camera.position(), 1.0f);
    f.ambientColor = glm::vec4(ambient, ambientStrength);
    const int n = std::min<int>(int(lights_.size()), kMaxLights);
    f.lightCount = glm::ivec4(n, 0, 0, 0);
    for (int i = 0; i < n; ++i) {
        f.lightPositionRange[i] = glm::vec4(lights_[std::size_t(i)].position, lights_[std::size_t(i)].range);
        f.lightColor[i] = glm::vec4(lights_[std::size_t(i)].color * lights_[std::size_t(i)].intensity, 1.0f);
    }
    const float w = float(std::max(1u, viewport.width)), h = float(std::max(1u, viewport.height));
    f.viewport = {w, h, 1.0f / w, 1.0f / h};
    f.time = {float(sceneTime), 0, 0, 0};
    return f;
}

void CBasicSceneManager::ensureObjectCapacity(std::size_t objects) {
    if (objects <= objectCapacity_ && objects_) return;
    std::size_t capacity = std::max<std::size_t>(64, objectCapacity_);
    while (capacity < objects) capacity *= 2;
    if (objects_) device_.destroyBuffer(objects_);
    objects_ = device_.createBuffer({.size = capacity * kObjectStride, .usage = render::BufferUsage::Dynamic,
                                     .bind = render::Bind::Uniform, .label = "scene.objects"});
    objectCapacity_ = capacity;
}

void CBasicSceneManager::draw(render::CRenderContext& ctx, std::span<const DrawItem> items, const glm::dmat4* view) {
    // One constants record per submesh draw, written in one upload.
    std::size_t records = 0;
    for (const auto& it : items) records += it.entity->mesh ? it.entity->mesh->submeshes().size() : 0;
    if (records == 0) return;
    ensureObjectCapacity(records);
    staging_.assign(records * kObjectStride, std::byte{0});
    std::size_t r = 0;
    for (const auto& it : items) {
        if (!it.entity->mesh) continue;
        const glm::mat4 world = view ? glm::mat4(*view * glm::dmat4(it.world)) : it.world;
        const glm::mat4 normal = glm::mat4(glm::transpose(glm::inverse(glm::mat3(world))));
        for (const auto& sub : it.entity->mesh->submeshes()) {
            const Material& m = it.entity->material ? *it.entity->material : sub.material;
            ObjectConstants c;
            c.model = world;
            c.normalMatrix = normal;
            c.diffuseOpacity = glm::vec4(m.diffuse, m.opacity);
            c.specularShininess = glm::vec4(m.specular, m.shininess);
            c.flags = glm::ivec4(sub.diffuse.valid() && !it.entity->material ? 1 : 0, 0, 0, 0);
            std::memcpy(staging_.data() + r++ * kObjectStride, &c, sizeof c);
        }
    }
    ctx.updateBuffer(objects_, staging_.data(), staging_.size());
    r = 0;
    for (const auto& it : items) {
        const CMesh* mesh = it.entity->mesh.get();
        if (!mesh) continue;
        ctx.setVertexBuffer(0, mesh->vertexBuffer());
        ctx.setIndexBuffer(mesh->indexBuffer());
        for (const auto& sub : mesh->submeshes()) {
            ctx.setUniformBuffer(Slot::ObjectBlock, objects_, r++ * kObjectStride, sizeof(ObjectConstants));
            // An untextured draw empties the slot: a stale view left bound would fail the draw.
            const bool textured = sub.diffuse.valid() && !it.entity->material;
            ctx.setShaderResource(Slot::DiffuseMap, textured ? sub.diffuse : render::ShaderResourceViewHandle{},
                                  materialSampler_);
            ctx.drawIndexed(sub.indexCount, sub.firstIndex);
        }
    }
}

std::size_t CBasicSceneManager::triangleCount() const {
    std::size_t n = 0;
    root_.visit([&](const CSceneNode& node) {
        for (const auto& e : node.entities())
            if (e.mesh) n += e.mesh->triangleCount();
    });
    return n;
}

std::vector<DrawItem> CDefaultSceneManager::collect(std::uint32_t passMask) const {
    std::vector<DrawItem> items;
    root_.visit([&](const CSceneNode& node) {
        for (const auto& e : node.entities())
            if ((e.passes & passMask) && e.mesh) items.push_back({&e, node.worldTransform()});
    });
    return items;
}

} // namespace rtgi
