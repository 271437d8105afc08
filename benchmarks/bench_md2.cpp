// MD2 keyframe animation: vertex-shader interpolation against CPU interpolation plus
// upload, N = 1, 16, 256 instances of sydney.md2, in one run.
//
//     rtgi-bench --benchmark_filter=Md2
//
// Each iteration renders one full frame (G-buffer, no AO, composite; 256 x 256 so fill
// costs little) with the GPU path and one with the CPU path (AnimationPath::Cpu:
// interpolateMd2 for every instance, one Stream-buffer upload, one draw per instance),
// each closed by finish(), and one of the same characters as static meshes. The
// benchmark's time is the GPU path's; counters: gpu_ms, cpu_ms, static_ms (means per
// frame) and cpu_over_gpu (the frame-time ratio). static_ms is not a floor: static
// meshes draw one call each, the GPU path one instanced call, and on llvmpipe 256 calls
// cost more than the whole keyframe interpolation. On llvmpipe vertex shaders
// run on the CPU too, so the GPU path's saving there is the upload and the scalar C++
// loop against llvmpipe's vectorised shader, not a GPU's parallelism.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>

#include "ao/CAORenderer.h"
#include "app/COffscreenRenderer.h"
#include "core/CResourceManager.h"
#include "core/Error.h"
#include "frames/FrameRig.h"
#include "model/ModelFactory.h"
#include "render/CRenderContext.h"
#include "scene/CAnimatedMesh.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CMesh.h"
#include "scene/SceneFraming.h"

namespace rtgi::bench {
namespace {

constexpr const char* kSydney = "/usr/share/assimp/models/MD2/sydney.md2";
constexpr std::uint32_t kSize = 256;

struct Md2Rig {
    // Its own AO renderer, camera and target on the frame benchmarks' device.
    COffscreenRenderer offscreen;
    render::CRenderDevice& device;
    std::shared_ptr<CAnimatedMesh> mesh;
    CCamera& camera;

    explicit Md2Rig(render::CRenderDevice& d)
        : offscreen(d, {.width = kSize, .height = kSize, .label = "md2.bench"}), device(d), camera(offscreen.camera()) {
        const C3DModel model = loadModel(kSydney);
        mesh = CAnimatedMesh::create(device, model, "sydney.md2");
        still = CMesh::create(device, model, "sydney.static");
    }

    // A square grid of n characters, each with its own animation and phase, all in view.
    // The same n characters as plain CMesh entities (frame 0), for comparison.
    std::shared_ptr<CMesh> still;
    std::unique_ptr<CDefaultSceneManager> scene(int n, bool animated = true) {
        auto s = std::make_unique<CDefaultSceneManager>(device);
        const int side = int(std::ceil(std::sqrt(double(n))));
        const float spacing = 40.0f;
        const auto& anims = mesh->animations();
        for (int i = 0; i < n; ++i) {
            CSceneNode& node = s->root().addChild("i" + std::to_string(i));
            node.setTranslation({float(i / side) * -spacing, 0.0f, (float(i % side) - float(side - 1) * 0.5f) * spacing});
            node.setRotation(zUpToYUp());
            if (animated)
                node.addEntity({.animated = mesh,
                                .animation = mesh->play(anims[std::size_t(i) % anims.size()].name, {.startTime = 0.137 * i})});
            else
                node.addEntity({.mesh = still});
        }
        s->lights().push_back({.name = "key", .position = {60, 200, 60}, .range = 5000});
        const float extent = float(side) * spacing;
        camera.setPerspective(glm::radians(60.0f), 1.0f, extent * 10.0f);
        camera.lookAt({extent * 0.6f + 60.0f, extent * 0.5f + 20.0f, 0.0f}, {-extent * 0.5f, 0.0f, 0.0f});
        return s;
    }

    double frameMs(CDefaultSceneManager& s, AnimationPath path, double time) {
        auto t0 = std::chrono::steady_clock::now();
        s.animationPath = path;
        s.update(time);
        offscreen.renderFrame(s, time);
        device.context().finish();
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
};

Md2Rig* rig(benchmark::State& state) {
    static std::unique_ptr<Md2Rig> r;
    static std::string why;
    if (!r && why.empty()) {
        try {
            if (!std::filesystem::exists(kSydney)) throw Error(kSydney, "absent (package assimp-testmodels)");
            r = std::make_unique<Md2Rig>(FrameRig::get().device());
        } catch (const std::exception& e) {
            why = e.what();
        }
    }
    if (!r) state.SkipWithError(why.c_str());
    return r.get();
}

void BM_Md2Animation(benchmark::State& state) {
    Md2Rig* r = rig(state);
    if (!r) return;
    const int n = int(state.range(0));
    auto scene = r->scene(n);
    auto still = r->scene(n, false);
    ao::AOSettings settings;
    settings.method = ao::AOMethod::None;
    r->offscreen.ao().setSettings(settings);
    double time = 0.0, gpu = 0.0, cpu = 0.0, base = 0.0;
    for (int i = 0; i < 3; ++i) r->frameMs(*scene, AnimationPath::Gpu, 0), r->frameMs(*scene, AnimationPath::Cpu, 0);
    std::int64_t frames = 0;
    for (auto _ : state) {
        time += 1.0 / 60.0;
        const double g = r->frameMs(*scene, AnimationPath::Gpu, time);
        const double c = r->frameMs(*scene, AnimationPath::Cpu, time);
        base += r->frameMs(*still, AnimationPath::Gpu, time);
        gpu += g;
        cpu += c;
        ++frames;
        state.SetIterationTime(g / 1000.0);
    }
    state.counters["instances"] = n;
    state.counters["gpu_ms"] = gpu / double(frames);
    state.counters["cpu_ms"] = cpu / double(frames);
    state.counters["cpu_over_gpu"] = gpu > 0 ? cpu / gpu : 0.0;
    state.counters["static_ms"] = base / double(frames);
    state.counters["triangles"] = double(r->mesh->triangleCount() * std::size_t(n));
}
BENCHMARK(BM_Md2Animation)->Arg(1)->Arg(16)->Arg(256)->UseManualTime()->Unit(benchmark::kMillisecond)->MinTime(1.0);

} // namespace
} // namespace rtgi::bench
