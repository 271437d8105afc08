#pragma once
// What the AO frame does to a technique's raw occlusion before the composite, whichever
// technique made it (an R16F buffer, 0 unoccluded .. 1 occluded):
//
//  - temporal accumulation (AOSettings::temporalOn): this frame blended into a history
//    that the renderer keeps across frames (two RGBA32F textures, ping-pong), reprojected
//    by the G-buffer's motion vectors and rejected where depth or normal disagree or the
//    point was off screen (shaders/temporal.frag). Each pixel counts its frames up to
//    kTemporalFrameCap, so a still view converges to the average of its frames.
//  - edge-aware spatial denoise (AOSettings::denoiseOn): two à-trous passes of a
//    joint-bilateral filter weighted by plane distance and normal agreement
//    (shaders/denoise.frag), so occlusion does not cross depth edges.
//
// CAORenderer owns one and adds its passes after the technique (and the blur, if on):
//
//     FGResource ao = technique->addPasses(...);
//     if (s.temporalOn()) ao = denoiser.addTemporalPass(add, ao, gbuffer, aoWidth, aoHeight);
//     if (s.denoiseOn()) ao = denoiser.addSpatialPasses(add, ao, gbuffer);
//     ...
//     denoiser.update(ctx, view, previousView);   // every frame, before the graph runs
//
// The history is forgotten (resetHistory) on every rebuild, resize and method change, and
// whenever a caller wants a fresh accumulation.
#include <cstdint>
#include <string>

#include <glm/glm.hpp>

#include "ao/techniques/AOTechnique.h"

namespace rtgi::ao {

// The most frames a history pixel averages; beyond it the blend is exponential (1/cap).
inline constexpr int kTemporalFrameCap = 32;
// The spatial denoise's à-trous levels (passes).
inline constexpr int kDenoiseLevels = 2;

// The G-buffer targets the passes read.
struct DenoiseInputs {
    FGResource normal, depth, motion;   // motion: only the temporal pass reads it
};

class CAODenoiser {
public:
    explicit CAODenoiser(const TechniqueServices& services);
    ~CAODenoiser();
    CAODenoiser(const CAODenoiser&) = delete;
    CAODenoiser& operator=(const CAODenoiser&) = delete;

    // Adds the "temporal" pass; allocates the history at this size (freed by releaseHistory).
    FGResource addTemporalPass(const AddPass& add, FGResource occlusion, const DenoiseInputs& in, std::uint32_t aoWidth,
                               std::uint32_t aoHeight);
    // Adds "denoise.1" and "denoise.2" (named by their tap spacing); with lastInComposite
    // only "denoise.1", and returns its output: the composite does the last level's taps
    // itself (composite.frag's AO_SOURCE 4, with lastLevelDefines()), and drawLastLevel
    // makes the denoised buffer for a reader.
    FGResource addSpatialPasses(const AddPass& add, FGResource occlusion, const DenoiseInputs& in, std::uint32_t aoWidth,
                                std::uint32_t aoHeight, bool lastInComposite = false);
    // "#define DENOISE_STEP 2\n#define DENOISE_TOLERANCE ...\n": the last level's constants.
    static std::string lastLevelDefines();
    // The last level into `target` from the level before's output and the G-buffer, outside
    // the graph (the shaders' resources bound here, unbound after).
    void drawLastLevel(render::CRenderContext& ctx, render::ShaderResourceViewHandle input,
                       render::ShaderResourceViewHandle depth, render::ShaderResourceViewHandle normal,
                       render::RenderTargetViewHandle target);

    // Frees the history textures (temporal off); the next addTemporalPass makes them again.
    void releaseHistory();
    // The next frame starts a new accumulation (its history is not read).
    void resetHistory();
    // Frames accumulated since the last reset (0 before the first).
    std::uint64_t historyFrames() const { return historyFrames_; }
    // The history textures as allocations (for CAORenderer::allocations()); empty when off.
    std::vector<FGAllocation> allocations() const;
    // The history the last frame wrote (RGBA32F: occlusion, frames, depth, packed normal).
    render::TextureHandle historyTexture() const;

    // This frame's constants: the view matrices of this frame and the last, in double
    // precision as the G-buffer's. Call once a frame before the graph runs; the temporal
    // pass then swaps the history.
    void update(render::CRenderContext& ctx, const glm::dmat4& view, const glm::dmat4& previousView);

private:
    TechniqueServices s_;
    render::ProgramHandle temporalProgram_, denoiseProgram_;
    render::PipelineHandle temporalPipeline_, denoisePipeline_;
    render::BufferHandle temporalConstants_, denoiseConstants_[kDenoiseLevels];
    struct History {
        render::TextureHandle texture;
        render::RenderTargetViewHandle rtv;
        render::ShaderResourceViewHandle srv;
    } history_[2];
    std::uint32_t historyWidth_ = 0, historyHeight_ = 0;
    int current_ = 0;                 // the history the next temporal pass writes
    std::uint64_t historyFrames_ = 0;
    FGResource in_, out_, normal_, depth_, motion_;
    FGResource spatial_[kDenoiseLevels + 1];
};

} // namespace rtgi::ao
