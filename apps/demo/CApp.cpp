#include "CApp.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>

#include "DefaultScene.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "app/ImageFile.h"
#include "app/TextureReadback.h"
#include "core/Error.h"
#include "core/Numbers.h"
#include "model/ModelFactory.h"
#include "render/CRenderContext.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CMesh.h"
#include "scene/SceneFraming.h"

namespace fs = std::filesystem;

namespace rtgi::demo {
namespace {

bool hasExtension(const fs::path& p, const char* ext) {
    std::string e = p.extension().string();
    for (auto& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e == ext;
}

std::string fmt(const char* f, double v) { return formatNumber(f, v); }

std::string vec(const glm::vec3& v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.3f,%.3f,%.3f", double(v.x), double(v.y), double(v.z));
    return buf;
}

const char* viewName(ao::DebugView v) {
    switch (v) {
    case ao::DebugView::Final: return "final";
    case ao::DebugView::AOOnly: return "ao";
    case ao::DebugView::Normals: return "normals";
    case ao::DebugView::Depth: return "depth";
    case ao::DebugView::Albedo: return "albedo";
    case ao::DebugView::BentNormals: return "bent normals";
    }
    return "?";
}

// The help overlay (F1): every key the demo reacts to.
const char* const kHelp[] = {
    "W A S D  move      E / Space  up      Q / C  down",
    "Shift  faster      Ctrl  slower       right mouse button  look",
    "M  mouse look always on/off           Home / R  reset view",
    "Tab  select next object or light      arrows / I J K L  move it",
    "PageUp / PageDown  move it up / down",
    "F3  AO method      - / +  samples /2 x2      [ / ]  radius /1.25 x1.25",
    ", / .  falloff     G / H  epsilon     V / B  strength",
    "F4  blur           F5  fp16 / fp32    F6  full / half resolution",
    "F7  neighbourhood  F8  AO on all light   F10  denoise   F11  temporal",
    "1-5  view: final, AO only, normals, depth, albedo",
    "F9  reference AO of this view (again: cancel)   6 / 7  view: reference, error",
    "F1  this help      F2  overlay        F12 / P  save the frame      Esc  quit",
};

} // namespace

CApp::~CApp() = default;

// ---- finding files ----------------------------------------------------------------------

std::vector<fs::path> CApp::dataPath() const {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& d : demo_.dataDirs) out.emplace_back(d);
    if (const char* env = std::getenv("RTGI_DATA"); env && *env) {
        std::string s = env;
        for (std::size_t start = 0; start <= s.size();) {
            auto colon = s.find(':', start);
            if (colon == std::string::npos) colon = s.size();
            if (colon > start) out.emplace_back(s.substr(start, colon - start));
            start = colon + 1;
        }
    }
    // The shared scene data beside a checkout: <source>/../shared/scenes, or found by
    // walking up from the executable (<exe>/../../shared/scenes and above).
    if (auto src = CResourceManager::sourceTree(); !src.empty() && fs::is_directory(src.parent_path() / "shared/scenes", ec))
        out.push_back((src.parent_path() / "shared/scenes").lexically_normal());
    fs::path exeDir = fs::read_symlink("/proc/self/exe", ec).parent_path();
    for (int up = 0; up < 5 && !exeDir.empty() && exeDir != exeDir.root_path(); ++up, exeDir = exeDir.parent_path())
        if (fs::is_directory(exeDir / "shared/scenes", ec)) {
            out.push_back(exeDir / "shared/scenes");
            break;
        }
    // The installed scene files (and the source tree's scenes/ for a build tree).
    if (auto inst = CResourceManager::installDataDir(); !inst.empty() && fs::is_directory(inst / "scenes", ec))
        out.push_back(inst / "scenes");
    if (auto src = CResourceManager::sourceTree(); !src.empty() && fs::is_directory(src / "scenes", ec)) out.push_back(src / "scenes");
    // Debian's packaged test models (assimp-testmodels) for the MD2 characters.
    if (fs::is_directory("/usr/share/assimp/models", ec)) out.emplace_back("/usr/share/assimp/models");
    std::vector<fs::path> unique;
    for (auto& p : out)
        if (std::find(unique.begin(), unique.end(), p) == unique.end()) unique.push_back(p);
    return unique;
}

fs::path CApp::findSceneFile(const std::string& name) const {
    std::error_code ec;
    const fs::path p = name;
    if (fs::is_regular_file(p, ec) || p.is_absolute()) return p;
    for (const auto& d : dataPath())
        if (fs::is_regular_file(d / p, ec)) return d / p;
    return p;   // the loader's error names it
}

// ---- building the scene -----------------------------------------------------------------

void CApp::placeCamera(const glm::vec3& centre, const glm::vec3& size, bool character) {
    const float extent = std::max({size.x, size.y, size.z, 1e-6f});
    if (character) {
        // A character: look at it from the front, a little above.
        camera().lookAt(centre + glm::vec3(extent * 1.6f, extent * 0.3f, 0), centre);
    } else {
        // An interior (Sponza, Sibenik): stand inside, look along the longer horizontal axis.
        const bool alongX = size.x >= size.z;
        const glm::vec3 axis = alongX ? glm::vec3(1, 0, 0) : glm::vec3(0, 0, 1);
        const float half = (alongX ? size.x : size.z) * 0.4f;
        const glm::vec3 eye = centre - axis * half + glm::vec3(0, -size.y * 0.25f, 0);
        camera().lookAt(eye, centre + axis * half + glm::vec3(0, -size.y * 0.2f, 0));
    }
}

void CApp::addDefaultLights(const glm::vec3& centre, const glm::vec3& size) {
    const float extent = std::max({size.x, size.y, size.z, 1e-6f});
    // One above the centre, one moving through the scene, sized to it.
    scene().lights().push_back({.name = "key", .position = centre + glm::vec3(0, size.y * 0.45f, 0),
                                .color = {1.0f, 0.95f, 0.85f}, .intensity = 1.0f, .range = extent * 1.5f});
    CLight moving{.name = "moving", .position = centre, .color = {0.6f, 0.7f, 1.0f}, .intensity = 0.7f, .range = extent * 0.6f};
    moving.animator = [centre, size](CLight& l, double t) {
        const float a = float(t) * 0.5f;
        l.position = centre + glm::vec3(std::cos(a) * size.x * 0.35f, -size.y * 0.2f, std::sin(a) * size.z * 0.35f);
    };
    scene().lights().push_back(moving);
}

// An MD2 model file: animated on the GPU (CAnimatedMesh), --instances N of it in a grid,
// each with its own phase (and, with no --animation, its own animation after the first).
// MD2 is Z-up, facing +X; the nodes turn it Y-up. Returns the bounds of all instances.
Bounds CApp::addAnimatedInstances(const C3DModel& model, const fs::path& file) {
    auto mesh = CAnimatedMesh::create(device(), model, file.filename().string());
    if (demo_.cpuAnimation) scene().animationPath = AnimationPath::Cpu;
    const Bounds mb = mesh->bounds();
    const glm::vec3 ms = mb.max - mb.min;
    const float spacing = std::max(ms.x, ms.y) * 1.5f;
    const int n = demo_.instances, side = int(std::ceil(std::sqrt(double(n))));
    const glm::quat zUp = zUpToYUp();
    const auto& anims = mesh->animations();
    Bounds all;
    for (int i = 0; i < n; ++i) {
        AnimationOptions o{.startTime = 0.37 * i};
        AnimationState a = !demo_.animation.empty() ? mesh->play(demo_.animation, o)
                           : i == 0             ? mesh->playDefault(o)
                                                : mesh->play(anims[std::size_t(i) % anims.size()].name, o);
        CSceneNode& node = scene().root().addChild("md2." + std::to_string(i));
        node.setTranslation({-float(i / side) * spacing, 0.0f, (float(i % side) - float(side - 1) * 0.5f) * spacing});
        node.setRotation(zUp);
        node.addEntity({.animated = mesh, .animation = std::move(a)});
        const Bounds placed = transformBounds(mb, node.localTransform());
        all.add(placed.min);
        all.add(placed.max);
    }
    return all;
}

void CApp::loadModelFile(const fs::path& file) {
    C3DModel model = loadModel(file);
    const bool animated = model.format == ModelFormat::Md2 && model.keyframes;
    if (!animated && (demo_.instances != 1 || !demo_.animation.empty()))
        throw Error(file.string(), "--instances and --animation need an MD2 model");
    Bounds b;
    if (animated) {
        b = addAnimatedInstances(model, file);
    } else {
        auto mesh = CMesh::create(device(), model, file.filename().string());
        scene().root().addChild("model").addEntity({.mesh = mesh});
        b = model.bounds();
    }
    const SceneFraming f = frameScene(b);
    if (!demo_.aoGiven.radius) aoSettings().radius = f.aoRadius;
    camera().setPerspective(1.0471976f, f.nearPlane, f.farPlane);
    if (!model.cameras.empty()) camera().lookAt(model.cameras.front().position, model.cameras.front().target);
    else placeCamera(f.centre, f.size, model.format == ModelFormat::Md2);
    addDefaultLights(f.centre, f.size);
    scene().ambientStrength = 0.5f;
    moveSpeed_ = f.extent * 0.15f;
}

void CApp::loadJsonScene(const fs::path& file) {
    const SceneDescription d = parseSceneFile(file, {.dataPath = dataPath()});
    const ao::AOOverrides sceneAO = ao::readAOSection(d.ao, d.file);   // checked before anything loads
    if (d.resources) resources().load(*d.resources);
    if (d.builtin == "default") buildDefaultScene(device(), scene(), camera());

    // Models: one GPU mesh per file, shared by its instances (a crowd of one MD2).
    std::map<fs::path, std::pair<std::shared_ptr<CMesh>, C3DModel>> loaded;
    // MD2 models animate on the GPU: one CAnimatedMesh (frames uploaded once) per file.
    std::map<fs::path, std::shared_ptr<CAnimatedMesh>> animatedMeshes;
    Bounds all;
    bool allCharacters = !d.models.empty();
    for (std::size_t i = 0; i < d.models.size(); ++i) {
        const SceneModel& m = d.models[i];
        auto it = loaded.find(m.path);
        if (it == loaded.end()) {
            C3DModel model;
            try {
                model = loadModel(m.path);
            } catch (const std::exception& e) {
                throw Error(file.string() + ": /models/" + std::to_string(i) + "/path", e.what());
            }
            const bool keyframed = model.format == ModelFormat::Md2 && model.keyframes;
            auto mesh = keyframed ? nullptr : CMesh::create(device(), model, m.path.filename().string());
            if (keyframed) animatedMeshes[m.path] = CAnimatedMesh::create(device(), model, m.path.filename().string());
            it = loaded.emplace(m.path, std::pair{mesh, std::move(model)}).first;
        }
        const C3DModel& model = it->second.second;
        allCharacters = allCharacters && model.format == ModelFormat::Md2;
        CSceneNode& node = scene().root().addChild(m.name);
        node.setTranslation(m.transform.translate);
        node.setRotation(m.transform.rotate);
        node.setScale(m.transform.scale);
        if (auto am = animatedMeshes.find(m.path); am != animatedMeshes.end()) {
            // Each instance its own phase, so a crowd of one model does not move in step.
            const AnimationOptions options{.fps = 10.0f * (m.animation ? m.animation->speed : 1.0f),
                                           .startTime = 0.37 * double(i)};
            AnimationState state;
            try {
                state = m.animation ? am->second->play(m.animation->name, options) : am->second->playDefault(options);
            } catch (const std::exception& e) {
                throw Error(file.string() + ": /models/" + std::to_string(i) + "/animation", e.what());
            }
            node.addEntity({.animated = am->second, .animation = std::move(state), .selectable = m.selectable});
        } else {
            node.addEntity({.mesh = it->second.first, .selectable = m.selectable});
        }
        if (m.animation) animations_.push_back({&node, *m.animation});
        const Bounds b = model.bounds();
        if (b.empty()) continue;
        const Bounds placed = transformBounds(b, node.localTransform());
        all.add(placed.min);
        all.add(placed.max);
    }
    // No model (the built-in room alone): a 10 m box at the origin.
    if (all.empty()) all.add(glm::vec3(-5.0f)), all.add(glm::vec3(5.0f));
    const SceneFraming f = frameScene(all);
    if (d.builtin.empty()) {
        aoSettings().radius = f.aoRadius;
        placeCamera(f.centre, f.size, allCharacters);
        scene().ambientStrength = 0.5f;
        moveSpeed_ = f.extent * 0.15f;
    }

    for (const SceneLight& l : d.lights) {
        CLight light{.name = l.name, .position = l.position, .color = l.colour, .intensity = l.intensity, .range = l.range};
        if (l.circle) {
            const LightCircle c = *l.circle;
            light.animator = [c](CLight& self, double t) {
                const float a = float(t) * c.speed;
                self.position = c.centre + glm::vec3(std::cos(a) * c.radius, 0.0f, std::sin(a) * c.radius);
            };
        }
        scene().lights().push_back(light);
    }
    if (scene().lights().empty()) addDefaultLights(f.centre, f.size);
    if (d.ambient) scene().ambientStrength = *d.ambient;

    const SceneCamera& cam = d.camera;
    const float nearPlane = cam.nearPlane.value_or(d.builtin.empty() ? f.nearPlane : 0.1f);
    const float farPlane = cam.farPlane.value_or(d.builtin.empty() ? f.farPlane : 500.0f);
    camera().setPerspective(glm::radians(cam.fovDegrees), nearPlane, std::max(farPlane, nearPlane * 2));
    if (cam.eye) camera().lookAt(*cam.eye, *cam.target);
    if (!cam.path.empty()) {
        cameraPath_ = cam;
        const CameraKeyframe k = cam.poseAt(0);
        camera().lookAt(k.eye, k.target);
    }
    sceneAO.applyTo(aoSettings());
}

void CApp::collectSelectables() {
    selectables_.clear();
    auto walk = [&](auto&& self, CSceneNode& n) -> void {
        const bool selectable = std::any_of(n.entities().begin(), n.entities().end(), [](const CEntity& e) { return e.selectable; });
        if (selectable) selectables_.push_back({.node = &n, .name = n.name()});
        for (const auto& c : n.children()) self(self, *c);
    };
    for (const auto& c : scene().root().children()) walk(walk, *c);
    for (std::size_t i = 0; i < scene().lights().size(); ++i)
        selectables_.push_back({.light = int(i), .name = scene().lights()[i].name.empty() ? "light " + std::to_string(i)
                                                                                            : scene().lights()[i].name});
}

void CApp::createScene() {
    if (demo_.scene.empty()) {
        buildDefaultScene(device(), scene(), camera());
    } else {
        const fs::path file = findSceneFile(demo_.scene);
        if (hasExtension(file, ".json")) loadJsonScene(file);
        else loadModelFile(file);
    }
    // The command line wins over the scene file.
    demo_.aoGiven.applyTo(aoSettings());
    if (demo_.eye) {
        camera().lookAt(*demo_.eye, *demo_.target);
        cameraPath_.reset();
    }
    if (!demo_.aoOut.empty() && aoSettings().method == ao::AOMethod::None)
        throw Error("--ao-out needs an AO method (not --method none)");
    startEye_ = camera().position();
    startYaw_ = camera().yaw();
    startPitch_ = camera().pitch();
    collectSelectables();
    chooseMaterialAnisotropy();
    overlay_ = demo_.overlay.value_or(window().windowed());
    if (demo_.printPaths) {
        std::printf("rtgi-demo: shaders %s\n", resources().resolve(ResourceKind::Shader, "gbuffer.vert").parent_path().c_str());
        auto font = resources().find(ResourceKind::Font, "DejaVuSans.ttf");
        std::printf("rtgi-demo: font %s\n", font ? font->c_str() : "(none)");
        for (const auto& d : dataPath()) std::printf("rtgi-demo: data %s\n", d.c_str());
        std::fflush(stdout);
    }
}

// Material textures' anisotropic filtering: 4x where it is cheap on this device, else
// off (AnisotropyProbe.h). A probe that cannot run leaves the scene manager's 4x.
void CApp::chooseMaterialAnisotropy() {
    try {
        anisotropyCost_ = measureAnisotropyCost(device(), resources(), viewport().width, viewport().height);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rtgi-demo: anisotropy probe: %s\n", e.what());
        anisotropyCost_ = {};
    }
    scene().setMaterialAnisotropy(chooseAnisotropy(anisotropyCost_));
    if (!options().quiet)
        std::printf("rtgi-demo: %s\n", describeAnisotropy(scene().materialAnisotropy(), anisotropyCost_).c_str());
}

// ---- per frame --------------------------------------------------------------------------

void CApp::navigate(float dt) {
    auto& in = input();
    const bool fast = in.down(Key::LeftShift) || in.down(Key::RightShift);
    const bool slow = in.down(Key::LeftControl) || in.down(Key::RightControl);
    const float speed = moveSpeed_ * (fast ? 4.0f : 1.0f) * (slow ? 0.25f : 1.0f) * dt;
    glm::vec3 d(0.0f);
    if (in.down(Key::W)) d.z -= 1;
    if (in.down(Key::S)) d.z += 1;
    if (in.down(Key::A)) d.x -= 1;
    if (in.down(Key::D)) d.x += 1;
    float up = 0;
    if (in.down(Key::E) || in.down(Key::Space)) up += 1;
    if (in.down(Key::Q) || in.down(Key::C)) up -= 1;
    if (in.pressed(Key::M)) mouseLook_ = !mouseLook_;
    const bool look = mouseLook_ || in.down(MouseButton::Right);
    const float dx = float(in.mouseDeltaX()), dy = float(in.mouseDeltaY());
    const bool moved = d != glm::vec3(0.0f) || up != 0 || (look && (dx != 0 || dy != 0));
    if (moved) cameraPath_.reset();   // the user takes over from a benchmark path
    if (d != glm::vec3(0.0f)) camera().moveLocal(glm::normalize(d) * speed);
    if (up != 0) camera().moveWorld({0.0f, up * speed, 0.0f});
    if (look) camera().rotate(-dx * 0.003f, -dy * 0.003f);   // radians per pixel; mouse right turns right
    if (in.pressed(Key::Home) || in.pressed(Key::R)) {
        camera().setPosition(startEye_);
        camera().setYawPitch(startYaw_, startPitch_);
    }
}

void CApp::moveSelection(float dt) {
    auto& in = input();
    if (in.pressed(Key::Tab) && !selectables_.empty())
        selected_ = selected_ + 1 >= int(selectables_.size()) ? -1 : selected_ + 1;
    if (selected_ < 0) return;
    const bool fast = in.down(Key::LeftShift) || in.down(Key::RightShift);
    const bool slow = in.down(Key::LeftControl) || in.down(Key::RightControl);
    const float speed = moveSpeed_ * 0.5f * (fast ? 4.0f : 1.0f) * (slow ? 0.25f : 1.0f) * dt;
    // Along the camera's horizontal axes, so "up arrow" moves away from the viewer.
    glm::vec3 fwd = camera().forward();
    fwd.y = 0;
    fwd = glm::length(fwd) > 1e-6f ? glm::normalize(fwd) : glm::vec3(0, 0, -1);
    const glm::vec3 right = camera().right();
    glm::vec3 d(0.0f);
    if (in.down(Key::Up) || in.down(Key::I)) d += fwd;
    if (in.down(Key::Down) || in.down(Key::K)) d -= fwd;
    if (in.down(Key::Right) || in.down(Key::L)) d += right;
    if (in.down(Key::Left) || in.down(Key::J)) d -= right;
    if (in.down(Key::PageUp)) d.y += 1;
    if (in.down(Key::PageDown)) d.y -= 1;
    if (d == glm::vec3(0.0f)) return;
    d *= speed;
    Selectable& s = selectables_[std::size_t(selected_)];
    if (s.node) {
        s.node->setAnimator({});   // the user's hand replaces the animation
        s.node->setTranslation(s.node->translation() + d);
    } else if (s.light >= 0 && s.light < int(scene().lights().size())) {
        CLight& l = scene().lights()[std::size_t(s.light)];
        l.animator = {};
        l.position += d;
    }
}

void CApp::hotKeys() {
    auto& in = input();
    ao::AOSettings& s = aoSettings();
    if (in.pressed(Key::F1)) help_ = !help_;
    if (in.pressed(Key::F2)) overlay_ = !overlay_;
    if (in.pressed(Key::F3)) {   // none, then the techniques in registry order
        const auto techniques = ao::techniques();
        std::size_t i = 0;
        while (i < techniques.size() && techniques[i].method != s.method) ++i;
        s.method = s.method == ao::AOMethod::None ? techniques.front().method
                   : i + 1 < techniques.size()    ? techniques[i + 1].method
                                                  : ao::AOMethod::None;
        s.strength = ao::defaultSettings(s.method).strength;   // each method at its fitted strength
    }
    if (in.pressed(Key::Plus)) s.samples = std::min(256, s.samples * 2);
    if (in.pressed(Key::Minus)) s.samples = std::max(1, s.samples / 2);
    if (in.pressed(Key::RightBracket)) s.radius *= 1.25f;
    if (in.pressed(Key::LeftBracket)) s.radius /= 1.25f;
    for (const ao::ParameterSpec* p : ao::parameterTable())   // each technique's own hot keys
        for (bool up : {true, false})
            if (const Key k = up ? p->up : p->down; k != Key::Unknown && in.pressed(k))
                s.set(p->key, ao::stepParameter(*p, s.parameter(p->key), up));
    if (in.pressed(Key::B)) s.strength *= 1.25f;
    if (in.pressed(Key::V)) s.strength /= 1.25f;
    if (in.pressed(Key::F4)) s.blur = !s.blur;
    // Pressed, the method's default becomes an explicit value, flipped.
    if (in.pressed(Key::F10)) s.denoise = !s.denoiseOn();
    if (in.pressed(Key::F11)) s.temporal = !s.temporalOn();
    if (in.pressed(Key::F5)) s.fp32 = !s.fp32;
    if (in.pressed(Key::F6)) s.halfResolution = !s.halfResolution;
    if (in.pressed(Key::F8)) s.aoOnAllLight = !s.aoOnAllLight;
    const Key views[] = {Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::Num5};
    for (int v = 0; v < 5; ++v)
        if (in.pressed(views[v])) s.view = ao::DebugView(v), referencePicture_ = -1, referenceNote_.clear();
    if (in.pressed(Key::F9)) {
        if (reference_ && reference_->running()) reference_->cancel();
        else startReference_ = true;
    }
    for (int p = 0; p < 2; ++p)
        if (in.pressed(p ? Key::Num7 : Key::Num6)) {
            referencePicture_ = p;
            referenceNote_.clear();
        }
    if (in.pressed(Key::F12) || in.pressed(Key::P)) saveKeyScreenshot();
}

void CApp::saveKeyScreenshot() {
    const auto now = std::chrono::system_clock::now();
    const std::time_t t = std::chrono::system_clock::to_time_t(now);
    const int ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000);
    std::tm tm{};
    localtime_r(&t, &tm);
    char name[64];
    std::snprintf(name, sizeof name, "rtgi-%04d%02d%02d-%02d%02d%02d-%03d", tm.tm_year + 1900, tm.tm_mon + 1, tm.tm_mday,
                  tm.tm_hour, tm.tm_min, tm.tm_sec, ms);
    fs::path path = fs::path(demo_.screenshotDir) / (std::string(name) + ".png");
    std::error_code ec;
    for (int n = 2; fs::exists(path, ec); ++n) path = fs::path(demo_.screenshotDir) / (std::string(name) + "-" + std::to_string(n) + ".png");
    requestScreenshot(path.string());
    if (!options().quiet) std::printf("rtgi-demo: saving %s\n", path.c_str());
}

void CApp::update(double dt) {
    if (input().pressed(Key::Escape)) requestQuit();
    if (cameraPath_) {
        const CameraKeyframe k = cameraPath_->poseAt(timer().timeSeconds());
        camera().lookAt(k.eye, k.target);
    }
    navigate(float(dt));
    moveSelection(float(dt));
    hotKeys();
    if (reference_) {
        if (demo_.waitReference) reference_->wait();
        reference_->poll(camera(), int(renderViewport_.width), int(renderViewport_.height));
    }
    if (referencePicture_ >= 0 && !(reference_ && reference_->available())) {
        referenceNote_ = "no reference AO for this view: F9 computes it";
        referencePicture_ = -1;
    }
}

// ---- overlay ----------------------------------------------------------------------------

std::string CApp::selectionText() const {
    if (selected_ < 0 || selected_ >= int(selectables_.size())) return "selected: none (Tab selects)";
    const Selectable& s = selectables_[std::size_t(selected_)];
    auto& self = const_cast<CApp&>(*this);
    const glm::vec3 p = s.node ? s.node->translation() : self.scene().lights()[std::size_t(s.light)].position;
    char buf[160];
    std::snprintf(buf, sizeof buf, "selected: %s '%s' at (%.2f, %.2f, %.2f)", s.node ? "object" : "light", s.name.c_str(),
                  double(p.x), double(p.y), double(p.z));
    return buf;
}

ao::CAORenderer& CApp::aoRenderer() {
    if (!ao_) {
        ao_ = std::make_unique<ao::CAORenderer>(device(), resources());
        // Headless, frame N is the same picture every run: a method that traces the scene
        // waits for its BVH rather than showing the frames before it is built. A window keeps
        // drawing meanwhile (the overlay says the build is under way).
        ao_->waitForSceneBuild = !window().windowed();
    }
    return *ao_;
}

RenderScaleOptions CApp::renderScaleOptions() {
    // In a window the scale follows 30 fps unless told otherwise; headless (tests, reports)
    // it stays 1, so every number measured there is a full-size frame's.
    const bool follow = window().windowed() && !demo_.renderScale;
    return {.scale = demo_.renderScale.value_or(1.0f), .targetFps = demo_.targetFps.value_or(follow ? 30.0 : 0.0)};
}

// The time from the last frame's start to this one's (all of it: the 3D frame, the
// upscale, the overlay, the present) goes to the render scale.
void CApp::timeFrame() {
    const auto now = std::chrono::steady_clock::now();
    if (lastFrameStart_) {
        const double ms = std::chrono::duration<double, std::milli>(now - *lastFrameStart_).count();
        const double seconds = std::chrono::duration<double>(now.time_since_epoch()).count();
        // The scale holds while the reference AO of this view is computed or shown: it is of this size.
        const bool hold = startReference_ || referencePicture_ >= 0 || (reference_ && reference_->running());
        scaled_->frameTimed(ms, seconds, hold);
        if (demo_.printRenderScale)
            std::printf("rtgi-demo: frame %llu at %.3f s: %.2f ms, render scale %.4f%s\n",
                        static_cast<unsigned long long>(timer().frame()), seconds, ms, double(scaled_->scale()),
                        scaled_->settling() ? " (settling)" : "");
    }
    lastFrameStart_ = now;
}

void CApp::renderFrame(render::CRenderContext& ctx) {
    if (!scaled_) scaled_ = std::make_unique<ScaledFrame>(device(), resources(), renderScaleOptions());
    timeFrame();
    const ScaledFrame::Target view = scaled_->target(viewport(), frameColor(), frameRenderTarget());
    renderViewport_ = view.viewport;
    aoRenderer().setSettings(aoSettings_);
    aoRenderer().render(ctx, scene(), camera(), view.viewport, {view.colour, view.renderTarget}, timer().timeSeconds());
    if (startReference_) {
        startReference_ = false;
        if (!reference_) reference_ = std::make_unique<ReferenceView>(device(), resources());
        try {
            reference_->start(aoRenderer(), scene(), camera(), int(view.viewport.width), int(view.viewport.height));
        } catch (const std::exception& e) {
            referenceNote_ = std::string("reference AO: ") + e.what();
            std::fprintf(stderr, "rtgi-demo: reference AO: %s\n", e.what());
        }
    }
    if (referencePicture_ >= 0 && reference_)
        reference_->draw(ctx, view.renderTarget, ReferenceView::Picture(referencePicture_));
    scaled_->upscale(ctx, frameRenderTarget());
    if (overlay_) drawOverlay(ctx);
}

void CApp::drawOverlay(render::CRenderContext& ctx) {
    if (!font_) {
        try {
            font_ = std::make_unique<CFont>(device(), resources(), "DejaVuSans.ttf", 14);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "rtgi-demo: overlay off: %s\n", e.what());
            overlay_ = false;
            return;
        }
    }
    const ao::AOSettings& s = aoSettings();
    std::vector<std::string> lines;
    lines.push_back(fmt("%.1f fps", timer().fps()) + fmt("  %.2f ms", timer().frameMilliseconds()) + "  " +
                    std::to_string(viewport().width) + "x" + std::to_string(viewport().height) + "  " +
                    std::to_string(scene().triangleCount()) + " triangles");
    lines.push_back(scaled_->describe(viewport()));
    std::string passes = "GPU ms:";
    double total = 0;
    for (const auto& p : aoRenderer().passTimesMs()) passes += "  " + p.pass + fmt(" %.2f", p.ms), total += p.ms;
    lines.push_back(aoRenderer().passTimesMs().empty() ? "GPU ms: (waiting for timers)" : passes + fmt("  = %.2f", total));
    lines.push_back("anisotropic filtering " + std::to_string(scene().materialAnisotropy()) + "x" +
                    (anisotropyCost_.measured ? fmt("  (4x adds %.2f ms a frame here", anisotropyCost_.extraMs()) +
                                                    fmt("; kept up to %.2f ms)", kAnisotropyBudgetMs)
                                              : std::string("  (not measured)")));
    // The active method's parameters that have hot keys: numbers on the method's line,
    // choices (by value name) on the switches' line.
    std::string numbers, choices;
    const ao::TechniqueInfo* technique = ao::findTechnique(s.method);
    const std::span<const ao::ParameterSpec> own = technique ? technique->module.parameters : std::span<const ao::ParameterSpec>{};
    for (const ao::ParameterSpec& spec : own) {
        const ao::ParameterSpec* p = &spec;
        if ((p->up == Key::Unknown && p->down == Key::Unknown) || !p->readBy(technique->variant)) continue;
        const std::string value = ao::formatParameter(*p, s.parameter(p->key));
        if (p->kind == ao::ParameterKind::Choice) choices += "  " + value;
        else numbers += "  " + std::string(p->key) + " " + value;
    }
    lines.push_back("AO " + std::string(ao::toString(s.method)) +
                    (technique && technique->module.tracesScene ? "  rays a pixel " : "  samples ") + std::to_string(s.samples) +
                    fmt("  radius %.3g", s.radius) + numbers + fmt("  strength %.3g", s.strength));
    if (const ao::CSceneRays* rays = aoRenderer().sceneRays()) {
        std::string line = ao::describe(rays->stats());
        // The hybrid: what share of its rays the screen could not answer.
        if (const auto counts = aoRenderer().rayCounts(); counts && counts->cast > 0)
            line += fmt("  to the BVH %.1f %% of the rays", 100.0 * double(counts->traced) / double(counts->cast));
        lines.push_back(line);
    }
    lines.push_back(std::string("blur ") + (s.blur ? "on" : "off") + "  denoise " + (s.denoiseOn() ? "on" : "off") +
                    "  temporal " + (s.temporalOn() ? "on" : "off") + (s.fp32 ? "  fp32" : "  fp16") +
                    (s.halfResolution ? "  half res" : "  full res") + choices +
                    (s.aoOnAllLight ? "  AO on all light" : "  AO on ambient") + "  view " + currentViewName());
    const std::size_t selectionLine = lines.size();
    lines.push_back(selectionText());
    lines.push_back(help_ ? "" : "F1 help  F2 overlay");
    if (!referenceNote_.empty()) lines.push_back(referenceNote_);
    else if (reference_ && !reference_->status().empty()) lines.push_back(reference_->status());
    if (help_)
        for (const char* h : kHelp) lines.emplace_back(h);

    const float pad = 6, lh = font_->lineHeight();
    float width = 0;
    for (const auto& l : lines) width = std::max(width, font_->measure(l));
    const float w = std::min(width + 2 * pad, float(viewport().width)), h = std::min(lh * float(lines.size()) + 2 * pad, float(viewport().height));
    font_->addRect(0, 0, w, h, {0.0f, 0.0f, 0.0f, 0.55f});
    for (std::size_t i = 0; i < lines.size(); ++i)
        font_->addText(pad, pad + lh * float(i), lines[i], i == selectionLine && selected_ >= 0 ? glm::vec4(1.0f, 0.85f, 0.3f, 1.0f) : glm::vec4(1.0f));
    overlayBox_ = font_->bounds();
    overlayDrawn_ = true;
    font_->draw(ctx, frameRenderTarget(), viewport().width, viewport().height);
}

// ---- end --------------------------------------------------------------------------------

std::string CApp::currentViewName() const {
    if (referencePicture_ == int(ReferenceView::Picture::Reference)) return "reference";
    if (referencePicture_ == int(ReferenceView::Picture::Error)) return "error";
    return viewName(const_cast<CApp*>(this)->aoSettings().view);
}

void CApp::shutdown() {
    if (reference_) {
        // A run still going is cancelled (and says so); the GPU pictures go before the device.
        reference_->cancel();
        reference_->wait();
        reference_->poll(camera(), int(renderViewport_.width), int(renderViewport_.height));
        reference_->release();
    }
    if (demo_.printCamera)
        std::printf("rtgi-demo: camera eye %s target %s yaw %.4f pitch %.4f\n", vec(camera().position()).c_str(),
                    vec(camera().position() + camera().forward()).c_str(), double(camera().yaw()), double(camera().pitch()));
    if (demo_.printOverlayBox) {
        if (overlayDrawn_)
            std::printf("rtgi-demo: overlay box %d %d %d %d\n", int(std::floor(overlayBox_.x)), int(std::floor(overlayBox_.y)),
                        int(std::ceil(overlayBox_.width)), int(std::ceil(overlayBox_.height)));
        else std::printf("rtgi-demo: overlay box none\n");
    }
    std::fflush(stdout);
    // The occlusion is read back before the overlay's font goes: its uniform buffer is still
    // bound from the last frame's text, and a readback after destroying it would meet a stale handle.
    writeAoOut();
    font_.reset();
}

void CApp::writeAoOut() {
    if (demo_.aoOut.empty()) return;
    auto tex = aoRenderer().occlusionTexture();
    if (!device().texture(tex)) throw Error(demo_.aoOut, "no occlusion buffer to write");
    FloatImage occlusion;
    try {
        occlusion = readFloatImage(device(), tex, 1);
    } catch (const Error&) {
        throw Error(demo_.aoOut, "cannot read the occlusion buffer back");
    }
    writeImageFloat(demo_.aoOut, occlusion.width, occlusion.height, 1, occlusion.pixels.data());
}

std::string CApp::statisticsSuffix() const {
    const auto& s = const_cast<CApp*>(this)->aoSettings();
    std::string out = ", ao " + std::string(ao::toString(s.method));
    if (s.method != ao::AOMethod::None) out += " " + std::to_string(s.samples) + " samples" + (s.blur ? " blurred" : "") +
                                                     (s.denoiseOn() ? " denoised" : "") + (s.temporalOn() ? " temporal" : "");
    out += fmt(", radius %.4g", s.radius) + ", view " + currentViewName();
    return out;
}

} // namespace rtgi::demo
