#pragma once
// The frame-rate benchmarks' shared rig (bench_frames.cpp, the --thesis-table report):
// one offscreen renderer per process (GL on EGL: surfaceless on Mesa, the device platform
// on NVIDIA; app/COffscreenRenderer.h), the benchmark scenes loaded once and cached, and a frame runner that
// walks a scene's fixed camera path and reports median wall-clock frame time and median
// GPU time per pass.
//
//     FrameRig& rig = FrameRig::get();                 // throws rtgi::Error without EGL
//     BenchScene* s = rig.scene("sponza");             // nullptr: data absent (why: rig.whyAbsent)
//     FrameStats st = rig.run(*s, {.method = AOMethod::SSAO, .samples = 16}, 512, 512,
//                             {.warmup = 5, .frames = 120, .fetchBound = true});
//     st.medianMs; st.pass("ssao"); st.fetchBoundMs;
//
// Scene time advances a fixed 1/60 s a frame; frame i of a run puts the camera, the
// animated node and the moving light where frame i of every other run puts them, so two
// configurations are compared on the same pictures.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ao/CAORenderer.h"
#include "app/COffscreenRenderer.h"
#include "core/Numbers.h"
#include "render/BackendRegistry.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"

namespace rtgi::bench {

inline constexpr double kFrameStep = 1.0 / 60.0;   // fixed scene-time step per frame
inline constexpr int kPathFrames = 120;            // one loop of every camera path

struct CameraKey {
    glm::vec3 eye, target;
};

struct BenchScene {
    std::string name;          // "Sponza", "Sibenik", "Park", "Tess-<n>"
    std::string source;        // file it came from, or how it was built
    std::unique_ptr<CDefaultSceneManager> manager;
    std::vector<CameraKey> path;   // closed loop, kPathFrames frames long
    float aoRadius = 1.0f;         // the scene's own: 3 % of its diagonal (SceneFraming)
    float diagonal = 0;            // of the model's bounds, in its file's units
    float nearPlane = 0.1f, farPlane = 1000.0f;
    std::size_t triangles = 0;     // everything drawn, the moving object included
    bool animated = true;          // false: a static view (scaling scenes)

    // Camera and animation at frame index i (scene time i * kFrameStep).
    void place(CCamera& camera, std::uint64_t frame);
};

struct RunOptions {
    int warmup = 5;
    int frames = kPathFrames;
    // Also run SSAO's texel-fetch floor (shaders/fetchbound.frag) inside each frame, right
    // after the AO passes, and time it by its own query; the frame's wall time is reported
    // without it.
    bool fetchBound = false;
    std::uint64_t firstFrame = 0;
    bool staticFrame = false;      // every frame at firstFrame (scaling: one fixed view)
    int stride = 1;                // frame i measured is path frame firstFrame + i * stride
    bool frustumCulling = true;    // the G-buffer's (CAORenderer::frustumCulling), for A/B runs
    std::optional<DrawOrder> drawOrder;   // CAORenderer::drawOrder; empty: the renderer's default
    float radius = 0;              // AO radius in scene units; 0: the scene's aoRadius
};

// A sample's median and its spread (25th and 75th percentiles, linear interpolation).
struct Quartiles {
    double q1 = 0, median = 0, q3 = 0;
};
Quartiles quartiles(std::vector<double> v);

struct FrameStats {
    double medianMs = 0, meanMs = 0, minMs = 0, maxMs = 0;
    std::map<std::string, double> passMs;   // median GPU ms per pass (timer queries)
    std::vector<std::string> passOrder;     // the passes in the renderer's order
    std::map<std::string, Quartiles> passSpread;   // each pass's median and quartiles
    Quartiles frameSpread, fetchSpread;     // wall-clock frame, fetch-bound pass
    // The CPU side of the frame: the calling thread's CPU time in the draw and pass calls
    // (renderFrame), not the wait for the device to finish them nor the driver's own threads.
    Quartiles submitSpread;
    double gpuSumMs = 0;                    // sum of the pass medians
    double fetchBoundMs = 0;                // the fetch floor's median, when asked for
    // A method that traces the scene: the CPU side of its BVH a frame (CSceneRays: MD2
    // refits, the top level's build, the uploads), median and quartiles; 0 for the others.
    Quartiles bvhCpuSpread;
    double coverage = 0;                    // least fraction of pixels with a surface (every 24th frame)
    int frames = 0;
    // The G-buffer's static draws, mean per measured frame (DrawStats).
    double submeshes = 0, culledSubmeshes = 0, draws = 0, triangles = 0, textureChanges = 0;
    double pass(const std::string& name) const {
        auto it = passMs.find(name);
        return it == passMs.end() ? 0.0 : it->second;
    }
};

class FrameRig {
public:
    // The rig on `backend` (a name registered in render/BackendRegistry.h), made on first
    // use and kept for the process: one device each, so two backends compare in one run.
    static FrameRig& get(const std::string& backend = "gl");
    ~FrameRig();

    // Scenes: "sponza", "sibenik" (3DS), "park" (built in code), "tess:<segments>" (the
    // triangle-scaling scene); "sponza:as-loaded", "sibenik:as-loaded": the same models
    // uploaded without welding and reordering (MeshUploadOptions), to compare the two.
    // nullptr when the data is absent; whyAbsent says why.
    BenchScene* scene(const std::string& key);
    std::string whyAbsent(const std::string& key) const;

    // Runs warmup + frames frames at w x h and returns their statistics. One frame is
    // render() + finish(); wall-clock time around exactly that. `onFrame` (optional) gets
    // each measured frame's wall ms (the Google Benchmark mode feeds SetIterationTime).
    FrameStats run(BenchScene& s, const ao::AOSettings& settings, std::uint32_t w, std::uint32_t h,
                   const RunOptions& options, const std::function<void(double)>& onFrame = {});

    // One frame (for the Google Benchmark loop): renders frame `frame`, waits, returns
    // wall ms; pass times of the last finished frame in `passes`. With fetchBoundMs the
    // frame also runs the fetch floor: its ms (this frame's) go in *fetchBoundMs, and the
    // wall ms returned are less them. `radius` > 0 replaces the scene's AO radius.
    double frame(BenchScene& s, const ao::AOSettings& settings, std::uint32_t w, std::uint32_t h,
                 std::uint64_t frame, std::vector<ao::PassTime>* passes, double* fetchBoundMs, float radius = 0);
    double lastSubmitMs() const { return lastSubmitMs_; }   // frame()'s CPU side (FrameStats::submitSpread)
    const std::string& backendName() const { return backendName_; }

    render::CRenderDevice& device() { return offscreen_->device(); }
    // The scene's BVH while the method traces the scene (CAORenderer::sceneRays), else null.
    const ao::CSceneRays* sceneRays() { return offscreen_->ao().sceneRays(); }
    std::string renderer() const;
    std::string rendererVersion() const;
    std::string eglProvider() const;

private:
    explicit FrameRig(const std::string& backend);
    // Puts the fetch floor into the renderer's frame (on) or takes it out; either rebuilds
    // the frame graph, so only a change does anything.
    void useFetchFloor(bool on);
    // The floor's pipeline for SSAO's sample count and camera mode (built on first use).
    // It always reads full-resolution depth: with SSAO's depthMip on, `ssao / fetch` is
    // against the floor of the pass without the chain.
    render::PipelineHandle fetchPipeline(int samples, bool ortho);
    // Draws the floor into the probe's target (CAORenderer::setProbePass), timed.
    void fetchFloorPass(FGContext& c, const ao::CAORenderer::ProbeInputs& in);
    double coverage();

    std::unique_ptr<COffscreenRenderer> offscreen_;
    std::map<std::string, std::unique_ptr<BenchScene>> scenes_;
    std::map<std::string, std::string> absent_;
    // SSAO's texel-fetch floor (shaders/fetchbound.frag), one program per SSAO variant.
    std::map<std::pair<int, bool>, std::pair<render::ProgramHandle, render::PipelineHandle>> fetchVariants_;
    render::PipelineHandle fetchPipeline_;   // this frame's
    render::BufferHandle fetchConstants_;
    render::TimerQueryHandle fetchTimer_;
    bool fetchFloorOn_ = false, fetchRan_ = false;
    std::string backendName_;
    double lastSubmitMs_ = 0;
};

// The thesis's AO radius as a fraction of a scene's diagonal: "Our sphere has radius 15",
// on the Sibenik 3DS it measured, which our loader keeps in its file's units (turned Z-up
// to Y-up, not scaled), so 15 over that model's diagonal, the same fraction on the other
// scenes. `sibenik`: the loaded Sibenik scene, or nullptr without the file, when the
// fraction is the one measured on it once (15 / 152.8; 126 x 32.6 x 80 units).
inline float thesisRadiusFraction(const BenchScene* sibenik) {
    constexpr float kThesisRadius = 15.0f;
    return sibenik ? kThesisRadius / sibenik->diagonal : kThesisRadius / 152.8f;
}

// Least-squares slope of log(y) on log(x).
double logLogSlope(const std::vector<double>& x, const std::vector<double>& y);

} // namespace rtgi::bench
