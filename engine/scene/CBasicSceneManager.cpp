#include "scene/CBasicSceneManager.h"

#include <algorithm>
#include <cstring>

#include "core/Error.h"
#include "scene/CCamera.h"
#include "scene/CMesh.h"
#include "scene/CViewport.h"

namespace rtgi {
namespace {
// Uniform-buffer offsets must be multiples of the device's uniform offset alignment; 256
// is the largest any API or driver asks for, so one stride serves every backend.
constexpr std::size_t kObjectStride = 256;
static_assert(sizeof(ObjectConstants) <= kObjectStride);
} // namespace

CBasicSceneManager::CBasicSceneManager(render::CRenderDevice& device) : device_(device) {
    materialSampler_ = device_.createSampler({.mipFilter = render::MipFilter::Linear, .maxAnisotropy = materialAnisotropy_,
                                              .label = "material"});
}

void CBasicSceneManager::setMaterialAnisotropy(std::uint32_t maxAnisotropy) {
    materialAnisotropy_ = maxAnisotropy;
    if (materialSampler_) device_.destroySampler(materialSampler_);
    materialSampler_ = device_.createSampler({.mipFilter = render::MipFilter::Linear, .maxAnisotropy = maxAnisotropy,
                                              .label = "material"});
}

CBasicSceneManager::~CBasicSceneManager() {
    if (objects_) device_.destroyBuffer(objects_);
    if (materialSampler_) device_.destroySampler(materialSampler_);
    for (auto b : {animObjects_, instances_, cpuVertices_})
        if (b) device_.destroyBuffer(b);
}

void CBasicSceneManager::update(double sceneTime) {
    sceneTime_ = sceneTime;
    root_.update(sceneTime);
    for (auto& l : lights_)
        if (l.animator) l.animator(l, sceneTime);
}

FrameConstants CBasicSceneManager::frameConstants(const CCamera& camera, const CViewport& viewport, double sceneTime) const {
    FrameConstants f;
    f.view = camera.view();
    f.projection = camera.projection(viewport.aspect());
    f.viewProjection = f.projection * f.view;
    f.previousProjection = f.projection;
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

namespace {
// The last frame's transform of an item (model-view where `view` is given), and this
// frame's recorded in `seen` for the next; the item's own when there is no last frame.
template <class Map, class Get>
glm::mat4 previousTransform(const MotionHistory* motion, const DrawItem& it, const glm::dmat4* view, const Map& last,
                            Get worldOf) {
    const glm::mat4 now = view ? glm::mat4(*view * glm::dmat4(it.world)) : it.world;
    if (!motion || !motion->started) return now;
    auto at = last.find(it.entity);
    if (at == last.end()) return now;
    const glm::dmat4 before = glm::dmat4(worldOf(at->second));
    return view ? glm::mat4(motion->view * before) : glm::mat4(before);
}
} // namespace

void CBasicSceneManager::draw(render::CRenderContext& ctx, std::span<const DrawItem> items, const glm::dmat4* view,
                              MotionHistory* motion, const DrawOptions& options) {
    stats_ = {};
    // One constants record per submesh of every item, culled or not, written in one upload.
    std::size_t records = 0;
    for (const auto& it : items) records += it.entity->mesh ? it.entity->mesh->submeshes().size() : 0;
    if (records == 0) return;
    ensureObjectCapacity(records);
    staging_.assign(records * kObjectStride, std::byte{0});
    std::unordered_map<const CEntity*, glm::mat4> seen;
    std::size_t r = 0;
    for (const auto& it : items) {
        if (!it.entity->mesh) continue;
        const glm::mat4 world = view ? glm::mat4(*view * glm::dmat4(it.world)) : it.world;
        const glm::mat4 normal = glm::mat4(glm::transpose(glm::inverse(glm::mat3(world))));
        const glm::mat4 previous = motion ? previousTransform(motion, it, view, motion->world, [](const glm::mat4& m) { return m; })
                                          : world;
        if (motion) seen[it.entity] = it.world;
        for (const auto& sub : it.entity->mesh->submeshes()) {
            const Material& m = it.entity->material ? *it.entity->material : sub.material;
            ObjectConstants c;
            c.model = world;
            c.previousModel = previous;
            c.normalMatrix = normal;
            c.diffuseOpacity = glm::vec4(m.diffuse, m.opacity);
            c.specularShininess = glm::vec4(m.specular, m.shininess);
            c.flags = glm::ivec4(sub.diffuse.valid() && !it.entity->material ? 1 : 0, 0, 0, 0);
            std::memcpy(staging_.data() + r++ * kObjectStride, &c, sizeof c);
        }
    }
    ctx.updateBuffer(objects_, staging_.data(), staging_.size());
    if (motion) motion->world = std::move(seen);

    // What survives culling: per submesh (per chunk when front to back) its record,
    // texture, mesh and index ranges.
    drawList_.clear();
    ranges_.clear();
    const bool byDepth = options.order == DrawOrder::FrontToBack && options.frustum;
    r = 0;
    for (const auto& it : items) {
        const CMesh* mesh = it.entity->mesh.get();
        if (!mesh) continue;
        const Frustum::Planes planes = options.frustum ? options.frustum->planesFor(it.world) : Frustum::Planes{};
        for (const auto& sub : mesh->submeshes()) {
            const std::size_t record = r++;
            const std::size_t firstRange = ranges_.size(), firstDraw = drawList_.size();
            const bool textured = sub.diffuse.valid() && !it.entity->material;
            const SubmeshDraw draw{mesh, textured ? sub.diffuse : render::ShaderResourceViewHandle{}, record, firstRange, 0, 0.0};
            if (!options.frustum) {
                ranges_.push_back({sub.firstIndex, sub.indexCount});
            } else if (!Frustum::outside(planes, sub.bounds)) {
                for (const CMesh::Chunk& c : sub.chunks) {
                    if (sub.chunks.size() > 1 && Frustum::outside(planes, c.bounds)) {
                        ++stats_.culledChunks;
                        continue;
                    }
                    if (byDepth) {
                        // Plane 4 is the near plane: w + z grows with depth, perspective or ortho.
                        drawList_.push_back(draw);
                        drawList_.back().firstRange = ranges_.size();
                        drawList_.back().rangeCount = 1;
                        drawList_.back().depth = Frustum::nearestDistance(planes[4], c.bounds);
                        ranges_.push_back({c.firstIndex, c.indexCount});
                    } else if (ranges_.size() > firstRange && ranges_.back().first + ranges_.back().count == c.firstIndex) {
                        ranges_.back().count += c.indexCount;   // the next chunk: the same draw
                    } else {
                        ranges_.push_back({c.firstIndex, c.indexCount});
                    }
                }
            }
            if (ranges_.size() == firstRange) {
                ++stats_.culledSubmeshes;
                continue;
            }
            ++stats_.submeshes;
            if (drawList_.size() == firstDraw) {
                drawList_.push_back(draw);
                drawList_.back().rangeCount = ranges_.size() - firstRange;
            }
        }
    }
    if (byDepth)
        std::stable_sort(drawList_.begin(), drawList_.end(),
                         [](const SubmeshDraw& a, const SubmeshDraw& b) { return a.depth < b.depth; });
    else if (options.order == DrawOrder::Material)
        std::stable_sort(drawList_.begin(), drawList_.end(), [](const SubmeshDraw& a, const SubmeshDraw& b) {
            if (a.diffuse.id != b.diffuse.id) return a.diffuse.id < b.diffuse.id;
            return std::less<const CMesh*>()(a.mesh, b.mesh);
        });

    const CMesh* boundMesh = nullptr;
    render::ShaderResourceViewHandle boundView;
    std::size_t boundRecord = 0;
    IndexRange pending{0, 0};
    auto flush = [&] {
        if (!pending.count) return;
        ctx.drawIndexed(pending.count, pending.first);
        ++stats_.draws;
        stats_.triangles += pending.count / 3;
        pending = {0, 0};
    };
    for (std::size_t d = 0; d < drawList_.size(); ++d) {
        const SubmeshDraw& sd = drawList_[d];
        const bool sameRecord = d > 0 && sd.record == boundRecord;
        if (!sameRecord) flush();
        if (d == 0 || sd.mesh != boundMesh) {
            ctx.setVertexBuffer(0, sd.mesh->vertexBuffer());
            ctx.setIndexBuffer(sd.mesh->indexBuffer());
            boundMesh = sd.mesh;
            ++stats_.meshChanges;
        }
        if (!sameRecord) {
            ctx.setUniformBuffer(Slot::ObjectBlock, objects_, sd.record * kObjectStride, sizeof(ObjectConstants));
            boundRecord = sd.record;
        }
        // An untextured draw empties the slot: a stale view left bound would fail the draw.
        if (d == 0 || !(sd.diffuse == boundView)) {
            ctx.setShaderResource(Slot::DiffuseMap, sd.diffuse, materialSampler_);
            boundView = sd.diffuse;
            ++stats_.textureChanges;
        }
        for (std::size_t k = sd.firstRange; k < sd.firstRange + sd.rangeCount; ++k) {
            // A range that continues the pending one (the same submesh) joins its draw.
            if (pending.count && pending.first + pending.count == ranges_[k].first) {
                pending.count += ranges_[k].count;
                continue;
            }
            flush();
            pending = ranges_[k];
        }
    }
    flush();
}

std::size_t CBasicSceneManager::triangleCount() const {
    std::size_t n = 0;
    root_.visit([&](const CSceneNode& node) {
        for (const auto& e : node.entities()) {
            if (e.mesh) n += e.mesh->triangleCount();
            if (e.animated) n += e.animated->triangleCount();
        }
    });
    return n;
}

std::vector<DrawItem> CBasicSceneManager::collectAnimated(std::uint32_t passMask) const {
    std::vector<DrawItem> items;
    root_.visit([&](const CSceneNode& node) {
        for (const auto& e : node.entities())
            if ((e.passes & passMask) && e.animated && !e.mesh) items.push_back({&e, node.worldTransform()});
    });
    return items;
}

namespace {
// Grows a buffer to hold `bytes` (doubling), keeping the handle when it is big enough.
void reserveBuffer(render::CRenderDevice& device, render::BufferHandle& buffer, std::size_t& capacity, std::size_t bytes,
                   render::BufferUsage usage, std::uint32_t bind, const char* label) {
    if (buffer && bytes <= capacity) return;
    std::size_t c = std::max<std::size_t>(4096, capacity);
    while (c < bytes) c *= 2;
    if (buffer) device.destroyBuffer(buffer);
    buffer = device.createBuffer({.size = c, .usage = usage, .bind = bind, .label = label});
    capacity = buffer ? c : 0;
    if (!buffer) throw Error(label, "the device could not create a buffer of " + std::to_string(c) + " bytes");
}

ObjectConstants objectConstants(const glm::mat4& modelView, const Material& m, bool textured, std::uint32_t sourceCount) {
    ObjectConstants c;
    c.model = modelView;
    c.previousModel = modelView;
    c.normalMatrix = glm::mat4(glm::transpose(glm::inverse(glm::mat3(modelView))));
    c.diffuseOpacity = glm::vec4(m.diffuse, m.opacity);
    c.specularShininess = glm::vec4(m.specular, m.shininess);
    c.flags = glm::ivec4(textured ? 1 : 0, int(sourceCount), 0, 0);
    return c;
}
} // namespace

void CBasicSceneManager::drawAnimated(render::CRenderContext& ctx, std::span<const DrawItem> items, const glm::dmat4* view,
                                      render::PipelineHandle gpuPipeline, render::PipelineHandle cpuPipeline,
                                      MotionHistory* motion, const DrawOptions& options) {
    animatedStats_ = {};
    std::vector<DrawItem> visible;
    std::vector<const DrawItem*> hidden;
    for (const auto& it : items) {
        const CAnimatedMesh& mesh = *it.entity->animated;
        if (options.frustum && Frustum::outside(options.frustum->planesFor(it.world), mesh.bounds())) {
            hidden.push_back(&it);
            animatedStats_.culledSubmeshes += mesh.submeshes().size();
            continue;
        }
        visible.push_back(it);
        animatedStats_.submeshes += mesh.submeshes().size();
        animatedStats_.triangles += mesh.triangleCount();
    }
    drawAnimatedItems(ctx, visible, view, gpuPipeline, cpuPipeline, motion);
    if (!motion || hidden.empty()) return;
    // The poses drawing them would have recorded: their last transform and frames.
    if (visible.empty()) motion->animated.clear();
    for (const DrawItem* it : hidden) {
        glm::vec4 frames{0.0f};
        if (animationPath == AnimationPath::Gpu) {
            const AnimationSample s = it->entity->animation.sample(sceneTime_);
            frames = glm::vec4(float(s.frameA), float(s.frameB), s.blend, 0.0f);
        }
        motion->animated[it->entity] = {it->world, frames};
    }
}

void CBasicSceneManager::drawAnimatedItems(render::CRenderContext& ctx, std::span<const DrawItem> items,
                                           const glm::dmat4* view, render::PipelineHandle gpuPipeline,
                                           render::PipelineHandle cpuPipeline, MotionHistory* motion) {
    if (items.empty()) return;
    // Each item's last pose (MotionHistory), looked up before this frame's replaces it.
    std::unordered_map<const CEntity*, MotionHistory::Pose> seen;
    auto previousOf = [&](const DrawItem& it, const glm::vec4& frames) {
        MotionHistory::Pose before{glm::mat4(0.0f), frames};
        if (!motion) return before;
        before.world = previousTransform(motion, it, view, motion->animated, [](const MotionHistory::Pose& p) { return p.world; });
        if (motion->started)
            if (auto at = motion->animated.find(it.entity); at != motion->animated.end()) before.frames = at->second.frames;
        seen[it.entity] = {it.world, frames};
        return before;
    };
    auto modelView = [&](const DrawItem& it) { return view ? glm::mat4(*view * glm::dmat4(it.world)) : it.world; };
    auto textured = [](const DrawItem& it, const CAnimatedMesh::Submesh& sub) {
        return sub.material.texture(TextureRole::Diffuse) >= 0 && it.entity->animated->skin().valid() && !it.entity->material;
    };

    if (animationPath == AnimationPath::Cpu) {
        // The reference path: every item's vertices interpolated here and streamed up.
        std::size_t records = 0, vertices = 0;
        for (const auto& it : items) {
            records += it.entity->animated->submeshes().size();
            vertices += it.entity->animated->vertexCount();
        }
        reserveBuffer(device_, animObjects_, animObjectCapacity_, records * kObjectStride, render::BufferUsage::Dynamic,
                      render::Bind::Uniform, "scene.md2.objects");
        reserveBuffer(device_, cpuVertices_, cpuVertexCapacity_, vertices * sizeof(Vertex), render::BufferUsage::Stream,
                      render::Bind::Vertex, "scene.md2.cpuVertices");
        animStaging_.assign(records * kObjectStride, std::byte{0});
        cpuStaging_.clear();
        std::size_t r = 0;
        for (const auto& it : items) {
            const CAnimatedMesh& mesh = *it.entity->animated;
            mesh.interpolate(it.entity->animation.sample(sceneTime_), cpuScratch_);
            cpuStaging_.insert(cpuStaging_.end(), cpuScratch_.begin(), cpuScratch_.end());
            const glm::mat4 mv = modelView(it);
            const MotionHistory::Pose before = previousOf(it, glm::vec4(0.0f));
            for (const auto& sub : mesh.submeshes()) {
                ObjectConstants c = objectConstants(mv, it.entity->material ? *it.entity->material : sub.material,
                                                    textured(it, sub), mesh.sourceVertexCount());
                if (motion) c.previousModel = before.world;
                std::memcpy(animStaging_.data() + r++ * kObjectStride, &c, sizeof c);
            }
        }
        ctx.updateBuffer(animObjects_, animStaging_.data(), animStaging_.size());
        ctx.updateBuffer(cpuVertices_, cpuStaging_.data(), cpuStaging_.size() * sizeof(Vertex));
        ctx.setPipeline(cpuPipeline);
        r = 0;
        std::size_t firstVertex = 0;
        for (const auto& it : items) {
            const CAnimatedMesh& mesh = *it.entity->animated;
            ctx.setVertexBuffer(0, cpuVertices_, firstVertex * sizeof(Vertex));
            ctx.setIndexBuffer(mesh.indexBuffer());
            for (const auto& sub : mesh.submeshes()) {
                ctx.setUniformBuffer(Slot::ObjectBlock, animObjects_, r++ * kObjectStride, sizeof(ObjectConstants));
                ctx.setShaderResource(Slot::DiffuseMap, textured(it, sub) ? mesh.skin() : render::ShaderResourceViewHandle{},
                                      materialSampler_);
                ctx.drawIndexed(sub.indexCount, sub.firstIndex);
                ++animatedStats_.draws;
            }
            firstVertex += mesh.vertexCount();
        }
        if (motion) motion->animated = std::move(seen);
        return;
    }

    // GPU path: group by mesh (in first-seen order), one instance record per item.
    std::vector<const CAnimatedMesh*> meshes;
    std::vector<std::vector<const DrawItem*>> groups;
    for (const auto& it : items) {
        const CAnimatedMesh* m = it.entity->animated.get();
        auto at = std::find(meshes.begin(), meshes.end(), m);
        if (at == meshes.end()) {
            meshes.push_back(m);
            groups.emplace_back();
            at = meshes.end() - 1;
        }
        groups[std::size_t(at - meshes.begin())].push_back(&it);
    }
    // An entity's material override applies to every instance of its group: items with
    // different overrides of one mesh are drawn as separate groups.
    std::vector<std::vector<const DrawItem*>> split;
    std::vector<const CAnimatedMesh*> splitMeshes;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        std::vector<std::vector<const DrawItem*>> sub;
        for (const DrawItem* it : groups[g]) {
            auto same = [&](const std::vector<const DrawItem*>& v) {
                const auto& a = v.front()->entity->material;
                const auto& b = it->entity->material;
                return a.has_value() == b.has_value() &&
                       (!a || std::memcmp(&a->diffuse, &b->diffuse, sizeof(glm::vec3)) == 0);
            };
            auto f = std::find_if(sub.begin(), sub.end(), same);
            if (f == sub.end()) sub.push_back({it});
            else f->push_back(it);
        }
        for (auto& v : sub) {
            split.push_back(std::move(v));
            splitMeshes.push_back(meshes[g]);
        }
    }
    std::size_t records = 0;
    for (std::size_t g = 0; g < split.size(); ++g) records += splitMeshes[g]->submeshes().size();
    reserveBuffer(device_, animObjects_, animObjectCapacity_, records * kObjectStride, render::BufferUsage::Dynamic,
                  render::Bind::Uniform, "scene.md2.objects");
    reserveBuffer(device_, instances_, instanceCapacity_, items.size() * sizeof(Md2Instance), render::BufferUsage::Stream,
                  render::Bind::Vertex, "scene.md2.instances");
    animStaging_.assign(records * kObjectStride, std::byte{0});
    instanceStaging_.clear();
    std::size_t r = 0;
    for (std::size_t g = 0; g < split.size(); ++g) {
        const DrawItem& first = *split[g].front();
        for (const auto& sub : splitMeshes[g]->submeshes()) {
            const ObjectConstants c = objectConstants(glm::mat4(1.0f), first.entity->material ? *first.entity->material : sub.material,
                                                      textured(first, sub), splitMeshes[g]->sourceVertexCount());
            std::memcpy(animStaging_.data() + r++ * kObjectStride, &c, sizeof c);
        }
        for (const DrawItem* it : split[g]) {
            const glm::mat4 mv = modelView(*it);
            const glm::mat3 n = glm::transpose(glm::inverse(glm::mat3(mv)));
            const AnimationSample s = it->entity->animation.sample(sceneTime_);
            Md2Instance inst;
            inst.modelView = mv;
            for (int k = 0; k < 3; ++k) inst.normalMatrix[k] = glm::vec4(n[k], 0.0f);
            inst.frames = glm::vec4(float(s.frameA), float(s.frameB), s.blend, 0.0f);
            const MotionHistory::Pose before = previousOf(*it, inst.frames);
            inst.previousModelView = motion ? before.world : mv;
            inst.previousFrames = before.frames;
            instanceStaging_.push_back(inst);
        }
    }
    ctx.updateBuffer(animObjects_, animStaging_.data(), animStaging_.size());
    ctx.updateBuffer(instances_, instanceStaging_.data(), instanceStaging_.size() * sizeof(Md2Instance));
    if (motion) motion->animated = std::move(seen);
    ctx.setPipeline(gpuPipeline);
    r = 0;
    std::size_t firstInstance = 0;
    for (std::size_t g = 0; g < split.size(); ++g) {
        const CAnimatedMesh& mesh = *splitMeshes[g];
        mesh.bind(ctx, materialSampler_);
        ctx.setVertexBuffer(1, instances_, firstInstance * sizeof(Md2Instance));
        const auto count = std::uint32_t(split[g].size());
        for (const auto& sub : mesh.submeshes()) {
            ctx.setUniformBuffer(Slot::ObjectBlock, animObjects_, r++ * kObjectStride, sizeof(ObjectConstants));
            ctx.setShaderResource(Slot::DiffuseMap, textured(*split[g].front(), sub) ? mesh.skin() : render::ShaderResourceViewHandle{},
                                  materialSampler_);
            ctx.drawIndexed(sub.indexCount, sub.firstIndex, 0, count);
            ++animatedStats_.draws;
        }
        firstInstance += count;
    }
    // Empty the MD2 slots: a later pass must not find this mesh's views bound.
    for (std::uint32_t slot : {Md2Slot::Frames, Md2Slot::FrameParams, Md2Slot::Normals})
        ctx.setShaderResource(slot, {});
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
