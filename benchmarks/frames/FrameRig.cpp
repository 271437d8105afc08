#include "frames/FrameRig.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <numeric>

#include <time.h>

#include <glm/gtc/matrix_transform.hpp>

#include "BenchPaths.h"
#include "BuiltinBackends.h"
#include "ao/AOConstants.h"
#include "ao/techniques/SSAOTechnique.h"
#include "core/Error.h"
#include "model/ModelFactory.h"
#include "render/CRenderContext.h"
#include "render/CShaderSource.h"
#include "scene/CMesh.h"
#include "scene/MeshData.h"
#include "slots.glsl"
#include "scene/SceneFraming.h"

namespace rtgi::bench {
using namespace render;

double logLogSlope(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 2) return 0.0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double lx = std::log(std::max(x[i], 1e-300)), ly = std::log(std::max(y[i], 1e-300));
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    const double d = double(n) * sxx - sx * sx;
    return d == 0 ? 0.0 : (double(n) * sxy - sx * sy) / d;
}

Quartiles quartiles(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    auto at = [&](double p) {
        const double pos = p * double(v.size() - 1);
        const std::size_t lo = std::size_t(pos), hi = std::min(lo + 1, v.size() - 1);
        return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
    };
    return {at(0.25), at(0.5), at(0.75)};
}

namespace {

Material colored(const char* name, glm::vec3 diffuse) {
    Material m;
    m.name = name;
    m.diffuse = diffuse;
    m.specular = glm::vec3(0.1f);
    m.shininess = 16.0f;
    return m;
}

glm::vec3 lerpBox(const Bounds& b, glm::vec3 f) { return b.min + (b.max - b.min) * f; }

// A moving ball and a moving light for a scene of these bounds (floor at floorY): the
// thesis's scenes are dynamic, so every benchmark has one animated node and one light
// whose position changes every frame.
void addDynamics(BenchScene& s, render::CRenderDevice& device, const Bounds& b, float floorY) {
    const glm::vec3 size = b.max - b.min, centre = (b.min + b.max) * 0.5f;
    const float r = 0.03f * std::max(size.x, size.z);
    auto ball = CMesh::create(device, makeSphere(r, 16, 8), s.name + ".ball");
    s.triangles += ball->triangleCount();
    auto& node = s.manager->root().addChild("moving-ball");
    node.addEntity({.mesh = ball, .material = colored("ball", {0.8f, 0.35f, 0.3f})});
    node.setAnimator([centre, size, floorY, r](CSceneNode& n, double t) {
        const float a = float(t) * 0.9f;
        n.setTranslation({centre.x + std::cos(a) * size.x * 0.25f, floorY + r, centre.z + std::sin(a) * size.z * 0.2f});
    });
    const float extent = std::max({size.x, size.y, size.z});
    s.manager->lights().push_back({.name = "key", .position = centre + glm::vec3(0, size.y * 0.45f, 0),
                                   .color = {1.0f, 0.95f, 0.85f}, .intensity = 1.0f, .range = extent * 1.5f});
    CLight moving{.name = "moving", .position = centre, .color = {0.6f, 0.7f, 1.0f}, .intensity = 0.7f,
                  .range = extent * 0.6f};
    moving.animator = [centre, size](CLight& l, double t) {
        const float a = float(t) * 0.5f;
        l.position = centre + glm::vec3(std::cos(a) * size.x * 0.35f, -size.y * 0.2f, std::sin(a) * size.z * 0.35f);
    };
    s.manager->lights().push_back(moving);
    s.manager->ambientStrength = 0.5f;
}

// Park: the thesis names a "Park" scene of 29,174 polygons but does not publish it. This
// one is built in code to that size exactly: a 60 m x 60 m lawn (33 x 33 tiles), 48 trees
// (a trunk and two crowns each), 21 benches, 13 lamp posts, a fountain, plus the moving
// ball (16 x 8 sphere) every benchmark scene has. Placement is a fixed LCG: every run
// builds the same park.
constexpr std::size_t kParkTriangles = 29174;

void buildPark(BenchScene& s, render::CRenderDevice& device) {
    std::uint32_t state = 12345u;
    auto rnd = [&]() { state = state * 1664525u + 1013904223u; return float(state >> 8) / float(1u << 24); };
    auto add = [&](const MeshData& m, const char* label, const Material& mat) {
        auto mesh = CMesh::create(device, m, label);
        s.triangles += mesh->triangleCount();
        s.manager->root().addChild(label).addEntity({.mesh = mesh, .material = mat});
    };
    add(makePlane(60, 60, 33), "lawn", colored("grass", {0.35f, 0.55f, 0.25f}));
    MeshData trees, crowns, benches, lamps, fountain;
    for (int i = 0; i < 48; ++i) {
        // Two rings of trees around the central square, jittered.
        const float ring = i < 20 ? 12.0f : 22.0f, n = i < 20 ? 20.0f : 28.0f, k = float(i < 20 ? i : i - 20);
        const float a = 6.2831853f * (k + 0.3f * rnd()) / n, rr = ring + 2.0f * (rnd() - 0.5f);
        const glm::vec3 p{std::cos(a) * rr, 0, std::sin(a) * rr};
        const float h = 2.5f + 1.5f * rnd();
        trees.append(makeCylinder(0.25f, h, 12), glm::translate(glm::mat4(1), p));
        crowns.append(makeSphere(1.6f, 16, 10), glm::translate(glm::mat4(1), p + glm::vec3(0, h + 0.8f, 0)));
        crowns.append(makeSphere(1.1f, 12, 8), glm::translate(glm::mat4(1), p + glm::vec3(0.5f, h + 2.0f, 0.3f)));
    }
    for (int i = 0; i < 21; ++i) {
        const float a = 6.2831853f * float(i) / 21.0f, rr = 17.0f;
        glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1), {std::cos(a) * rr, 0, std::sin(a) * rr}), -a,
                                  glm::vec3(0, 1, 0));
        benches.append(makeBox({0.5f, 0.08f, 1.8f}), glm::translate(m, {0, 0.45f, 0}));     // seat
        benches.append(makeBox({0.08f, 0.5f, 1.8f}), glm::translate(m, {0.25f, 0.75f, 0})); // back
        benches.append(makeBox({0.4f, 0.45f, 0.1f}), glm::translate(m, {0, 0.22f, 0}));     // leg
    }
    for (int i = 0; i < 13; ++i) {
        const float a = 6.2831853f * (float(i) + 0.5f) / 13.0f, rr = 8.0f;
        const glm::vec3 p{std::cos(a) * rr, 0, std::sin(a) * rr};
        lamps.append(makeCylinder(0.08f, 3.5f, 8), glm::translate(glm::mat4(1), p));
        lamps.append(makeSphere(0.25f, 8, 4), glm::translate(glm::mat4(1), p + glm::vec3(0, 3.6f, 0)));
    }
    fountain.append(makeCylinder(3.0f, 0.6f, 48));
    fountain.append(makeCylinder(0.4f, 2.0f, 16));
    fountain.append(makeSphere(0.9f, 24, 12), glm::translate(glm::mat4(1), {0, 2.4f, 0}));
    add(trees, "trunks", colored("bark", {0.4f, 0.28f, 0.18f}));
    add(crowns, "crowns", colored("leaves", {0.2f, 0.45f, 0.2f}));
    add(benches, "benches", colored("wood", {0.55f, 0.4f, 0.25f}));
    add(lamps, "lamps", colored("iron", {0.2f, 0.2f, 0.22f}));
    add(fountain, "fountain", colored("stone", {0.75f, 0.73f, 0.7f}));
    Bounds b;
    b.add({-30, 0, -30});
    b.add({30, 8, 30});
    addDynamics(s, device, b, 0.0f);
    if (s.triangles != kParkTriangles)
        throw Error("park", "built " + std::to_string(s.triangles) + " triangles, expected " + std::to_string(kParkTriangles));
    s.aoRadius = frameScene(b).aoRadius;
    s.diagonal = frameScene(b).diagonal;
    s.nearPlane = 0.1f;
    s.farPlane = 200.0f;
    // A walk: in through the trees, round the fountain, out past the benches.
    s.path = {{{-26, 1.7f, 4}, {0, 1.5f, 0}}, {{-14, 1.7f, -10}, {2, 1.0f, -2}}, {{0, 1.8f, -6}, {8, 1.2f, 6}},
              {{10, 1.7f, 2}, {-6, 1.0f, 4}}, {{2, 2.5f, 12}, {-10, 1.0f, -10}}};
    s.source = "built in code (benchmarks/frames/FrameRig.cpp buildPark): lawn, 48 trees, 21 benches, 13 lamps, fountain";
}

// Sponza and Sibenik: an interior, walked along its long axis; keyframes in fractions of
// the bounding box so the path follows the model whatever its units.
void buildInterior(BenchScene& s, render::CRenderDevice& device, const std::filesystem::path& file,
                   const MeshUploadOptions& upload) {
    C3DModel model = loadModel(file);
    auto mesh = CMesh::create(device, model, s.name, upload);
    s.triangles += mesh->triangleCount();
    auto& node = s.manager->root().addChild("model");
    node.addEntity({.mesh = mesh});
    Bounds b = model.bounds();
    if (model.format == ModelFormat::ThreeDS) {
        // 3DS scenes are Z-up (Sibenik: z is its height); the camera's up is +Y.
        node.setRotation(zUpToYUp());
        b = turnZUpToYUp(b);
    }
    const glm::vec3 size = b.max - b.min;
    const bool alongX = size.x >= size.z;
    auto at = [&](float along, float up, float across) {
        return lerpBox(b, alongX ? glm::vec3(along, up, across) : glm::vec3(across, up, along));
    };
    s.path = {{at(0.10f, 0.18f, 0.50f), at(0.90f, 0.25f, 0.50f)}, {at(0.35f, 0.30f, 0.35f), at(0.80f, 0.15f, 0.65f)},
              {at(0.65f, 0.22f, 0.55f), at(0.95f, 0.45f, 0.40f)}, {at(0.85f, 0.30f, 0.50f), at(0.10f, 0.20f, 0.50f)},
              {at(0.50f, 0.55f, 0.60f), at(0.20f, 0.10f, 0.40f)}};
    const SceneFraming framing = frameScene(b);
    s.aoRadius = framing.aoRadius;
    s.diagonal = framing.diagonal;   // turning Z-up to Y-up keeps it; nothing is rescaled
    s.nearPlane = framing.nearPlane;
    s.farPlane = framing.farPlane;
    addDynamics(s, device, b, b.min.y + 0.02f * size.y);
    // Named inside the scenes folder: the report is committed, so no machine's path goes in it.
    s.source = (file.parent_path().filename() / file.filename()).string() + " (scenes folder)";
}

// Triangle scaling: 16 spheres on a floor seen from one fixed spot; `segments` raises
// their tessellation (triangles = 16 * segments * (segments - 2) + 2) while the picture,
// and so every pixel's AO work, stays the same.
void buildTess(BenchScene& s, render::CRenderDevice& device, int segments) {
    MeshData m = makePlane(12, 12, 1);
    for (int i = 0; i < 16; ++i)
        m.append(makeSphere(1.0f, segments, segments / 2),
                 glm::translate(glm::mat4(1), {-4.5f + 3.0f * float(i % 4), 1.0f, -4.5f + 3.0f * float(i / 4)}));
    auto mesh = CMesh::create(device, m, s.name);
    s.triangles = mesh->triangleCount();
    s.manager->root().addChild("spheres").addEntity({.mesh = mesh, .material = colored("white", glm::vec3(0.8f))});
    s.manager->lights().push_back({.name = "key", .position = {3, 8, 4}, .range = 40});
    s.path = {{{0, 6.5f, 7.5f}, {0, 0.5f, -0.5f}}};
    s.aoRadius = 0.8f;
    s.nearPlane = 0.1f;
    s.farPlane = 100.0f;
    s.animated = false;
    s.source = "16 spheres of " + std::to_string(segments) + " segments on a plane";
}

} // namespace

void BenchScene::place(CCamera& camera, std::uint64_t frame) {
    const double t = double(frame) * kFrameStep;
    if (animated) manager->update(t);
    if (path.size() == 1) {
        camera.lookAt(path[0].eye, path[0].target);
        return;
    }
    // Closed loop through the keys, smoothstep between neighbours, kPathFrames frames.
    const double u = double(frame % kPathFrames) / double(kPathFrames) * double(path.size());
    const std::size_t k = std::size_t(u) % path.size(), k1 = (k + 1) % path.size();
    float f = float(u - std::floor(u));
    f = f * f * (3.0f - 2.0f * f);
    camera.lookAt(glm::mix(path[k].eye, path[k1].eye, f), glm::mix(path[k].target, path[k1].target, f));
}

namespace {
// CPU time of the calling thread (not of the driver's worker threads, nor time waiting).
double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) * 1e-6;
}
} // namespace

FrameRig& FrameRig::get(const std::string& backend) {
    static std::map<std::string, std::unique_ptr<FrameRig>> rigs;
    auto& rig = rigs[backend];
    if (!rig) rig.reset(new FrameRig(backend));   // a failed backend throws and leaves none behind
    return *rig;
}

FrameRig::FrameRig(const std::string& backend) : backendName_(backend) {
    registerBuiltinBackends();
    offscreen_ = std::make_unique<COffscreenRenderer>(OffscreenOptions{.backend = backend, .debug = false, .label = "bench.frame"});
    fetchConstants_ = device().createBuffer({.size = sizeof(ao::SSAOConstants), .usage = BufferUsage::Dynamic,
                                             .bind = Bind::Uniform, .label = "fetchbound.params"});
    fetchTimer_ = device().createTimerQuery();
}

FrameRig::~FrameRig() {
    // The process is ending; the device goes with it. Scenes first: they hold meshes.
    scenes_.clear();
    offscreen_.reset();
}

std::string FrameRig::renderer() const { return offscreen_->backend().device->info().renderer; }
std::string FrameRig::rendererVersion() const { return offscreen_->backend().device->info().version; }
std::string FrameRig::eglProvider() const {
    const auto& b = offscreen_->backend();
    return b.surface ? b.surface->name() : "?";
}

BenchScene* FrameRig::scene(const std::string& key) {
    if (auto it = scenes_.find(key); it != scenes_.end()) return it->second.get();
    if (absent_.count(key)) return nullptr;
    auto s = std::make_unique<BenchScene>();
    s->manager = std::make_unique<CDefaultSceneManager>(device());
    try {
        if (key == "park") {
            s->name = "Park";
            buildPark(*s, device());
        } else if (const std::string model = key.substr(0, key.find(':')); model == "sponza" || model == "sibenik") {
            // "<model>:as-loaded": the GPU mesh in the file's vertex order, unwelded (CMesh.h).
            const bool asLoaded = key == model + ":as-loaded";
            if (!asLoaded && key != model) {
                absent_[key] = "unknown benchmark scene " + key;
                return nullptr;
            }
            const std::filesystem::path file = std::filesystem::path(scenesDir()) /
                                               (model == "sponza" ? "sponza/sponza.obj" : "sibenik-3ds/sibenik.3DS");
            if (!std::filesystem::exists(file)) {
                absent_[key] = file.string() + " not found (set RTGI_SCENES to the scenes folder)";
                return nullptr;
            }
            s->name = model == "sponza" ? "Sponza" : "Sibenik";
            buildInterior(*s, device(), file, {.optimize = !asLoaded});
        } else if (key.rfind("tess:", 0) == 0) {
            const int seg = std::max(4, std::atoi(key.c_str() + 5));
            s->name = "Tess-" + std::to_string(seg);
            buildTess(*s, device(), seg);
        } else {
            absent_[key] = "unknown benchmark scene " + key;
            return nullptr;
        }
    } catch (const std::exception& e) {
        absent_[key] = e.what();
        return nullptr;
    }
    // Material textures without anisotropic filtering: on llvmpipe 4x (the scene
    // manager's default) costs 5-8x in the G-buffer; the report measures both.
    s->manager->setMaterialAnisotropy(1);
    return (scenes_[key] = std::move(s)).get();
}

std::string FrameRig::whyAbsent(const std::string& key) const {
    auto it = absent_.find(key);
    return it == absent_.end() ? std::string() : it->second;
}

PipelineHandle FrameRig::fetchPipeline(int samples, bool ortho) {
    auto& v = fetchVariants_[{samples, ortho}];
    if (!v.second) {
        v.first = device().createProgram(loadProgramSources(offscreen_->resources(), "fullscreen.vert", "fetchbound.frag",
                                                            ao::ssaoDefines(samples, ortho)));
        if (!v.first) throw Error("fetchbound.frag", "shader program failed to build");
        PipelineDesc p{.program = v.first, .label = "fetchbound"};
        p.raster.cull = CullMode::None;
        p.depth.test = Toggle::Off;
        p.depth.write = Toggle::Off;
        v.second = device().createPipeline(p);
    }
    return v.second;
}

void FrameRig::useFetchFloor(bool on) {
    if (on == fetchFloorOn_) return;
    fetchFloorOn_ = on;
    if (!on) {
        offscreen_->ao().setProbePass({});
        return;
    }
    offscreen_->ao().setProbePass([this](FGContext& c, const ao::CAORenderer::ProbeInputs& in) { fetchFloorPass(c, in); });
}

// The fetch floor: the G-buffer the frame just drew, the renderer's AOView, noise and
// sampler, and SSAO's constants for this frame's settings (set in frame()), into the
// probe's R16F target, the size of ao.raw.
void FrameRig::fetchFloorPass(FGContext& c, const ao::CAORenderer::ProbeInputs& in) {
    auto& ctx = c.ctx;
    fetchRan_ = true;
    ctx.beginTimer(fetchTimer_);
    ctx.setShaderResource(RTGI_TEX_AO_NORMAL, c.srv(in.normal), in.pointSampler);
    ctx.setShaderResource(RTGI_TEX_AO_DEPTH, c.srv(in.depth), in.pointSampler);
    ctx.setShaderResource(RTGI_TEX_AO_NOISE, in.noise, in.pointSampler);
    ctx.beginRenderPass({.colors = {{.view = c.rtv(in.target)}}});
    ctx.setPipeline(fetchPipeline_);
    ctx.setUniformBuffer(RTGI_BLOCK_AO_VIEW, in.view);
    ctx.setUniformBuffer(RTGI_BLOCK_SSAO_PARAMS, fetchConstants_);
    ctx.draw(3);
    ctx.endRenderPass();
    ctx.endTimer(fetchTimer_);
    for (std::uint32_t slot : {RTGI_TEX_AO_NORMAL, RTGI_TEX_AO_DEPTH, RTGI_TEX_AO_NOISE}) ctx.setShaderResource(slot, {});
}

double FrameRig::coverage() {
    if (!offscreen_->ao().gbufferTextures().depth) return 0.0;
    const FloatImage depth = offscreen_->depth();
    std::size_t hit = 0;
    for (float d : depth.pixels) hit += d > 0.0f;
    return depth.pixels.empty() ? 0.0 : double(hit) / double(depth.pixels.size());
}

double FrameRig::frame(BenchScene& s, const ao::AOSettings& settings, std::uint32_t w, std::uint32_t h,
                       std::uint64_t index, std::vector<ao::PassTime>* passes, double* fetchBoundMs, float radius) {
    ao::AOSettings st = settings;
    st.radius = radius > 0 ? radius : s.aoRadius;
    offscreen_->ao().setSettings(st);
    offscreen_->camera().setPerspective(1.0471976f, s.nearPlane, s.farPlane);
    offscreen_->resize(w, h);
    auto& ctx = device().context();
    useFetchFloor(fetchBoundMs != nullptr);
    if (fetchBoundMs) {
        // SSAO's constants as its pass gets them (temporal accumulation off: noise offset 0).
        const ao::AOSettings& used = offscreen_->ao().settings();
        const ao::SSAOConstants k = ao::ssaoConstants(used);
        ctx.updateBuffer(fetchConstants_, &k, sizeof k);
        fetchPipeline_ = fetchPipeline(used.samples, offscreen_->camera().mode() == CCamera::Mode::Ortho);
    }
    fetchRan_ = false;
    const auto start = std::chrono::steady_clock::now();
    const double threadStart = threadCpuMs();
    s.place(offscreen_->camera(), index);
    offscreen_->renderFrame(*s.manager, double(index) * kFrameStep);
    lastSubmitMs_ = threadCpuMs() - threadStart;
    ctx.finish();
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (passes) *passes = offscreen_->ao().passTimesMs();
    if (fetchBoundMs) {
        // This frame's: its commands are finished.
        *fetchBoundMs = fetchRan_ ? ctx.timerMilliseconds(fetchTimer_, true).value_or(0.0) : 0.0;
        ms = std::max(0.0, ms - *fetchBoundMs);
    }
    return ms;
}

FrameStats FrameRig::run(BenchScene& s, const ao::AOSettings& settings, std::uint32_t w, std::uint32_t h,
                         const RunOptions& o, const std::function<void(double)>& onFrame) {
    FrameStats st;
    std::vector<double> wall, fetch, bvhCpu, submit;
    std::map<std::string, std::vector<double>> passes;
    std::vector<ao::PassTime> pt;
    // This run's culling and order; the renderer's own come back after it.
    const bool defaultCulling = offscreen_->ao().frustumCulling;
    const DrawOrder defaultOrder = offscreen_->ao().drawOrder;
    offscreen_->ao().frustumCulling = o.frustumCulling;
    if (o.drawOrder) offscreen_->ao().drawOrder = *o.drawOrder;
    for (int i = 0; i < o.warmup; ++i)
        frame(s, settings, w, h, o.staticFrame ? o.firstFrame : o.firstFrame + std::uint64_t(i), nullptr, nullptr, o.radius);
    for (int i = 0; i < o.frames; ++i) {
        const std::uint64_t index = o.staticFrame ? o.firstFrame : o.firstFrame + std::uint64_t(i) * std::uint64_t(std::max(1, o.stride));
        double fb = 0;
        const double ms = frame(s, settings, w, h, index, &pt, o.fetchBound ? &fb : nullptr, o.radius);
        if (i % 24 == 0) st.coverage = i == 0 ? coverage() : std::min(st.coverage, coverage());
        wall.push_back(ms);
        submit.push_back(lastSubmitMs_);
        if (onFrame) onFrame(ms);
        if (o.fetchBound) fetch.push_back(fb);
        if (const ao::CSceneRays* rays = offscreen_->ao().sceneRays()) {
            const ao::SceneRaysStats& r = rays->stats();
            bvhCpu.push_back(r.refitMs + r.topLevelMs + r.uploadMs);
        }
        const DrawStats& d = s.manager->lastDrawStats();
        st.submeshes += double(d.submeshes);
        st.culledSubmeshes += double(d.culledSubmeshes);
        st.draws += double(d.draws);
        st.triangles += double(d.triangles);
        st.textureChanges += double(d.textureChanges);
        for (const auto& p : pt) {
            if (!passes.count(p.pass)) st.passOrder.push_back(p.pass);
            passes[p.pass].push_back(p.ms);
        }
    }
    for (double* v : {&st.submeshes, &st.culledSubmeshes, &st.draws, &st.triangles, &st.textureChanges})
        *v /= double(std::max(1, o.frames));
    offscreen_->ao().frustumCulling = defaultCulling;
    offscreen_->ao().drawOrder = defaultOrder;
    st.frames = o.frames;
    st.frameSpread = quartiles(wall);
    st.fetchSpread = quartiles(fetch);
    st.submitSpread = quartiles(submit);
    if (!bvhCpu.empty()) st.bvhCpuSpread = quartiles(bvhCpu);
    for (const auto& [name, v] : passes) st.passSpread[name] = quartiles(v);
    if (!wall.empty()) {
        st.medianMs = median(wall);
        st.meanMs = std::accumulate(wall.begin(), wall.end(), 0.0) / double(wall.size());
        st.minMs = *std::min_element(wall.begin(), wall.end());
        st.maxMs = *std::max_element(wall.begin(), wall.end());
    }
    for (auto& [name, v] : passes) st.gpuSumMs += st.passMs[name] = median(v);
    st.fetchBoundMs = fetch.empty() ? 0.0 : median(fetch);
    return st;
}

} // namespace rtgi::bench
