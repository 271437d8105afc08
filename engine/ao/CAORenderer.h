#pragma once
// The multipass ambient-occlusion frame (thesis 4.3): G-buffer → AO (the method's
// technique, techniques/TechniqueRegistry.h) → optional depth-aware blur → optional
// temporal accumulation and edge-aware denoise (CAODenoiser.h) → Phong composite, built
// as a frame graph so each setting allocates only what it needs:
//
//     CAORenderer ao(device, resources);
//     ao.setSettings({.method = AOMethod::SSAO, .samples = 16, .radius = 0.5f, .blur = true});
//     ao.render(ctx, scene, camera, viewport, {frameTexture, frameRtv}, sceneTime);
//     ao.passTimesMs();          // GPU milliseconds per pass, from timer queries
//     ao.occlusionTexture();     // the final AO buffer (R16F), for --ao-out and tests
//
// Settings change at run time: parameters take effect next frame; method, blur, denoise,
// temporal, precision and resolution rebuild the graph (and its targets) first.
//
// Fewer full-screen passes: the composite does the AO's last step itself where it can.
// With the blur as the AO's last stage at full resolution it does the vertical blur taps
// (no blur.v pass, no ao.blurred target), with the edge-aware denoise as the last stage
// the last à-trous level (no denoise.2, no ao.denoised); at half resolution it upsamples the AO with a
// joint-bilateral filter (depth- and normal-aware, shaders/include/upsample.glsl). Readers
// of the AO buffer lose nothing: occlusionTexture() and fullResolutionOcclusion() run the
// step the composite fused (blur.v, or the upsample) on demand, after the frame, with the
// same shader code, into a target kept for them. setFusedPasses(false) builds every step
// as a pass of its own (the composite then only fetches the final AO), for comparisons:
//
//     ao.render(...);                      // gbuffer, ssao, blur.h, composite
//     ao.occlusionTexture();               // runs blur.v now: the buffer the composite used
//
// With temporal accumulation the G-buffer also writes motion vectors (gbuffer.motion,
// RGBA16F: xy = uv - last uv, z = last depth / depth) from the last frame's camera and
// each entity's last transform and MD2 frames (MotionHistory in CBasicSceneManager.h), and
// the renderer keeps the AO history between frames. A fresh accumulation starts on every
// rebuild and resize, and on resetHistory():
//
//     ao.setSettings({.method = AOMethod::SSAO, .temporal = true});
//     ao.resetHistory();
//     for (int i = 0; i < 16; ++i) ao.render(...);   // the AO buffer averages 16 frames
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ao/AOConstants.h"
#include "ao/CAODenoiser.h"
#include "ao/CSceneRays.h"
#include "ao/AOSettings.h"
#include "ao/techniques/AOTechnique.h"
#include "framegraph/CFrameGraph.h"
#include "core/CResourceManager.h"
#include "scene/CBasicSceneManager.h"
#include "scene/CCamera.h"
#include "scene/CViewport.h"

namespace rtgi::ao {

struct FrameTarget {
    render::TextureHandle texture;
    render::RenderTargetViewHandle rtv;
};

struct PassTime {
    std::string pass;
    double ms = 0;
};

class CAORenderer {
public:
    // `resources` must outlive the renderer: the composite's program for a combination of
    // view, AO source and light count is built from it when a frame first needs it.
    CAORenderer(render::CRenderDevice& device, const CResourceManager& resources);
    ~CAORenderer();
    CAORenderer(const CAORenderer&) = delete;
    CAORenderer& operator=(const CAORenderer&) = delete;

    void setSettings(const AOSettings& settings);
    const AOSettings& settings() const { return settings_; }

    void render(render::CRenderContext& ctx, CBasicSceneManager& scene, const CCamera& camera,
                const CViewport& viewport, const FrameTarget& frame, double sceneTime);

    // The last finished GPU times per executed pass (a frame or two behind).
    const std::vector<PassTime>& passTimesMs() const { return times_; }
    // The next frame starts a new temporal accumulation (and TechniqueFrame::frameIndex
    // starts again from 0).
    void resetHistory();
    // Frames rendered since the last rebuild, resize or resetHistory() (what techniques
    // get as TechniqueFrame::frameIndex).
    std::uint64_t sequenceFrame() const { return sequence_; }
    // The final AO buffer (after blur, if any) at the AO's resolution; invalid with
    // AOMethod::None. Where the composite fused the blur's vertical pass or the last
    // denoise level, the first call after a frame runs that pass into a target of its own
    // (then kept until the next rebuild).
    render::TextureHandle occlusionTexture();
    // The AO at the G-buffer's resolution as the composite applied it: occlusionTexture()
    // at full resolution; at half resolution its joint-bilateral upsample (run on demand
    // like the fused blur, or the unfused graph's upsample pass). What rtgi-tradeoff
    // measures.
    render::TextureHandle fullResolutionOcclusion();
    // The technique's bent normals at the AO's resolution (RGBA16F: view-space unit
    // direction, w 1 where there is a surface): GTAO and the bitmask with their bentNormals
    // parameter on; invalid otherwise. Not blurred, denoised or accumulated.
    render::TextureHandle bentNormalTexture() const;
    // On (the default): the composite fuses the blur's vertical pass and the half-resolution
    // upsample. Off: each is a pass and a target of its own. Rebuilds the graph.
    void setFusedPasses(bool fused);
    bool fusedPasses() const { return fused_; }
    // Read-only access to the ND-buffer targets of the last compiled graph, for tests and
    // debug tools that check them (no NaN, no Inf); a handle is invalid where its resource
    // was culled or the method does not make it (coarse: the technique's first
    // intermediate buffer, HAAO far/combined's coarse ND-buffer). Valid
    // until the next rebuild; read them after render(), before settings change.
    // motion: the motion vectors (only with temporal accumulation on).
    struct GBufferTextures {
        render::TextureHandle normal, depth, albedo, coarse, motion;
    };
    GBufferTextures gbufferTextures() const;
    // What the compiled graph holds and runs (tests assert exact sets).
    // The history the last frame wrote (RGBA32F: occlusion, frames, linear depth, packed
    // normal; temporal.frag); invalid with temporal accumulation off.
    render::TextureHandle historyTexture() const { return denoiser_->historyTexture(); }
    // The graph's allocations and the temporal history's (ao.history0, ao.history1).
    std::vector<FGAllocation> allocations() const;
    std::vector<std::string> executedPasses() const { return graph_.executedPasses(); }

    // The scene's BVH on the GPU while the method traces the scene (rtao): null otherwise,
    // so a method that does not trace costs nothing for it. Its stats() are what the overlay
    // shows (trees still building, the top level's and the MD2 refits' milliseconds).
    const CSceneRays* sceneRays() const { return sceneRays_.get(); }
    // The last frame's rays and how many went to the BVH, for methods that count them
    // (hybrid); nothing for the others. Reads back (waits for that frame).
    std::optional<AOTechnique::RayCounts> rayCounts() { return active_ ? active_->rayCounts(device_.context()) : std::nullopt; }
    // Off (the default, the demo): a mesh's tree is built in the background and traced once
    // it is in. On (tests, rtgi-tradeoff, rtgi-bench): render() waits for the trees, so
    // every frame traces the whole scene.
    bool waitForSceneBuild = false;

    render::ClearColor background{0.62f, 0.72f, 0.85f, 1.0f};
    // The G-buffer draws only what the camera's frustum can hold (DrawOptions::frustum):
    // the same pixels, fewer triangles. Off: everything collected is drawn (A/B runs).
    bool frustumCulling = true;
    // The order of the G-buffer's draws (DrawOrder). Submitted: no other measured faster
    // on llvmpipe (rtgi-bench --culling-ab, docs/benchmarks.md); the pictures are the same.
    DrawOrder drawOrder = DrawOrder::Submitted;

    // Benchmarks only (rtgi-bench's SSAO fetch floor, benchmarks/frames/FrameRig.h): a pass
    // of the caller's that runs inside every frame, in the same command stream, right after
    // the AO technique's passes. It reads the G-buffer and draws into a target of its own
    // (R16F, the AO buffer's size) that the graph keeps and nothing reads; it binds what it
    // needs itself and times itself (passTimesMs does not list it). An empty function
    // removes it; a change rebuilds the graph.
    struct ProbeInputs {
        FGResource normal, depth, target;
        render::BufferHandle view;                  // AOView for the AO buffer's size
        render::ShaderResourceViewHandle noise;     // the techniques' 4x4 noise
        render::SamplerHandle pointSampler;
    };
    using ProbePass = std::function<void(FGContext&, const ProbeInputs&)>;
    void setProbePass(ProbePass probe);

private:
    void build(std::uint32_t width, std::uint32_t height, const FrameTarget& frame);
    void addTimedPass(const std::string& name, std::function<void(FGBuilder&)> setup,
                      std::function<void(FGContext&)> execute);
    void addGBufferPass(std::uint32_t width, std::uint32_t height);
    void addBlurPasses(std::uint32_t aoWidth, std::uint32_t aoHeight, bool vertical);
    void addUpsamplePass(std::uint32_t width, std::uint32_t height);
    void addCompositePass();
    void addProbePass(std::uint32_t aoWidth, std::uint32_t aoHeight);
    void updateComposite(render::CRenderContext& ctx, CBasicSceneManager& scene);
    // The composite's program for this frame's view, AO source, lights and options.
    render::PipelineHandle compositePipeline();
    // A pass the composite fused, run on demand into `readback` (made at w x h on first use).
    struct Readback {
        render::TextureHandle texture;
        render::RenderTargetViewHandle rtv;
        std::size_t frame = ~std::size_t(0);   // frameIndex_ it was run for
    };
    render::TextureHandle runReadback(Readback& readback, const char* label, FGResource sizeOf,
                                      const std::function<void(render::RenderTargetViewHandle)>& draw);
    void releaseReadbacks();
    void collectTimes();

    render::CRenderDevice& device_;
    CFrameGraph graph_;
    AOSettings settings_;
    bool dirty_ = true;
    std::uint32_t builtWidth_ = 0, builtHeight_ = 0;
    FrameTarget builtFrame_;

    // Per-frame inputs the pass lambdas read.
    CBasicSceneManager* scene_ = nullptr;
    glm::dmat4 view_{1.0};
    glm::dmat4 clipFromWorld_{1.0};   // this frame's projection * view, for culling

    // The G-buffer's programs, [0] without and [1] with the motion target (MOTION in
    // gbuffer.vert/.frag): a frame without temporal AO computes no last pose.
    struct GBufferPrograms {
        render::ProgramHandle program, md2Program;
        render::PipelineHandle pipeline, md2Pipeline;
    };
    GBufferPrograms gbuffer_[2];
    render::ProgramHandle blurHProgram_, blurVProgram_;
    render::PipelineHandle blurHPipeline_, blurVPipeline_;
    // The joint-bilateral upsample, [0] for smoothed AO and [1] for raw AO (upsample.glsl's
    // UPSAMPLE_SMOOTH; upsampleSmooth() picks).
    render::ProgramHandle upsamplePrograms_[2];
    render::PipelineHandle upsamplePipelines_[2];
    const CResourceManager& resources_;
    // One composite program per combination of compile-time options met so far.
    struct CompositeProgram {
        render::ProgramHandle program;
        render::PipelineHandle pipeline;
    };
    std::map<std::string, CompositeProgram> composites_;
    int compositeLights_ = 0;
    // Where the composite's AO comes from (composite.frag's AO_SOURCE).
    enum class AOSource { None = 0, Buffer = 1, BlurPairs = 2, Upsample = 3, Denoise = 4 } aoSource_ = AOSource::None;
    bool fused_ = true;
    // 1 where the AO reaches the upsample raw (no blur, no denoise, no history): the upsample
    // then smooths over 3x3 texels instead of 2x2 (shaders/include/upsample.glsl).
    int upsampleSmooth() const;
    // The composite shows the technique's bent normals (DebugView::BentNormals, and it makes them).
    bool showsBent() const;
    Readback blurred_, denoised_, upsampled_;
    render::BufferHandle frameConstants_, viewConstants_, blurHConstants_, blurVConstants_, compositeConstants_;
    render::TextureHandle noise_;
    render::ShaderResourceViewHandle noiseView_;
    render::SamplerHandle pointSampler_, linearSampler_;
    // One instance of every technique module (techniqueModules() order); the method's row
    // picks the active one and its variant.
    std::vector<std::unique_ptr<AOTechnique>> techniques_;
    AOTechnique* active_ = nullptr;
    const TechniqueModule* activeModule_ = nullptr;
    int variant_ = 0;
    std::unique_ptr<CSceneRays> sceneRays_;
    // The graph's resources; pass lambdas read them when they run (after setup filled them),
    // so a field a later pass reassigns (occlusion: the last stage's output) is never
    // what an earlier pass reads: the blur reads raw, the technique's own output.
    struct Resources {
        // blurH: (occlusion, depth) pairs; occlusion: the final AO buffer, invalid where the
        // composite fuses the blur's vertical pass; full: the unfused half-resolution upsample;
        // compositeAO: what the composite reads.
        // bent: the technique's bent normals, if it makes them.
        FGResource out, normal, depth, albedo, zbuffer, motion, raw, blurH, blurV, occlusion, full, compositeAO, bent;
    } r_;
    std::unique_ptr<CAODenoiser> denoiser_;
    // The last frame, for motion vectors; forgotten on every rebuild.
    MotionHistory motion_;
    glm::mat4 previousProjection_{1.0f};
    std::uint64_t sequence_ = 0;
    ProbePass probe_;
    FGResource probeTarget_;

    struct Timer {
        std::string pass;
        render::TimerQueryHandle query[3];
        bool pending[3] = {false, false, false};
    };
    std::vector<Timer> timers_;
    std::size_t frameIndex_ = 0;
    std::vector<PassTime> times_;
};

} // namespace rtgi::ao
