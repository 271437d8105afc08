#pragma once
// The immediate context: sets state, draws, clears, copies, reads back and times GPU
// work, Direct3D 11's ID3D11DeviceContext in spirit. Get it from CRenderDevice::context().
//
//     ctx.setRenderTargets({albedoRtv, normalRtv}, depthDsv);
//     ctx.setViewport({});                          // whole target
//     ctx.clearRenderTarget(albedoRtv, {0, 0, 0, 1});
//     ctx.clearDepthStencil(depthDsv, 1.0f);
//     ctx.setPipeline(gbufferPipeline);
//     ctx.setVertexBuffer(0, vertices);
//     ctx.setIndexBuffer(indices);
//     ctx.setUniformBuffer(0, frameConstants);
//     ctx.setShaderResource(0, diffuseSrv, linearSampler);
//     ctx.drawIndexed(indexCount);
//
// State persists between draws until changed. Handles are resolved at draw time, so a
// resource destroyed while still bound makes the next draw fail validation
// (RTGI-V-HANDLE-STALE) rather than draw garbage.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <vector>

#include "render/Descriptions.h"
#include "render/IBackendDriver.h"

namespace rtgi::render {

namespace detail { class CDeviceCore; }

class CRenderContext {
public:
    // Made by CRenderDevice, which owns it; get it from CRenderDevice::context().
    explicit CRenderContext(detail::CDeviceCore& core);

    // Up to kMaxRenderTargets colour targets and an optional depth target, all the same
    // size. setDefaultRenderTarget() selects the window's back buffer.
    void setRenderTargets(std::initializer_list<RenderTargetViewHandle> colors,
                          DepthStencilViewHandle depth = {});
    void setRenderTargets(std::span<const RenderTargetViewHandle> colors, DepthStencilViewHandle depth);
    void setDefaultRenderTarget(std::uint32_t width, std::uint32_t height);
    void setViewport(const Viewport& viewport);

    void clearRenderTarget(RenderTargetViewHandle view, const ClearColor& color);
    void clearDepthStencil(DepthStencilViewHandle view, float depth = 1.0f, std::uint8_t stencil = 0);
    void clearDefault(const ClearColor& color, float depth = 1.0f);

    void setPipeline(PipelineHandle pipeline);
    void setVertexBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset = 0);
    void setIndexBuffer(BufferHandle buffer, IndexType type = IndexType::UInt32, std::size_t offset = 0);
    // size 0: from offset to the buffer's end.
    void setUniformBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset = 0, std::size_t size = 0);
    // A null view empties the slot; a null sampler uses linear filtering, clamp to edge.
    void setShaderResource(std::uint32_t slot, ShaderResourceViewHandle view, SamplerHandle sampler = {});

    void updateBuffer(BufferHandle buffer, const void* data, std::size_t size, std::size_t offset = 0);
    // Replaces one mip level; data is tightly packed in the texture's format.
    void updateTexture(TextureHandle texture, const void* data, std::uint32_t mip = 0);
    void generateMips(TextureHandle texture);

    void draw(std::uint32_t vertexCount, std::uint32_t firstVertex = 0,
              std::uint32_t instanceCount = 1, std::uint32_t firstInstance = 0);
    void drawIndexed(std::uint32_t indexCount, std::uint32_t firstIndex = 0, std::int32_t baseVertex = 0,
                     std::uint32_t instanceCount = 1, std::uint32_t firstInstance = 0);

    void copyTexture(TextureHandle dst, TextureHandle src);
    // Synchronous readback; rows come bottom row first (GL and image-file order differ:
    // callers that save images flip). Returns false (and records why) on a bad request.
    bool readPixels(TextureHandle texture, std::vector<std::byte>& out, ReadFormat format = ReadFormat::RGBA8,
                    const Rect& rect = {}, std::uint32_t mip = 0);
    bool readDefault(std::uint32_t width, std::uint32_t height, std::vector<std::byte>& outRGBA8);
    // Copies a colour texture to the window's back buffer (scaled); a no-op headless.
    void blitToDefault(TextureHandle texture, std::uint32_t width, std::uint32_t height);

    // GPU timing: begin/end bracket work; the result arrives some frames later.
    void beginTimer(TimerQueryHandle query);
    void endTimer(TimerQueryHandle query);
    // Milliseconds, or nothing while the GPU is still busy (wait = true blocks).
    std::optional<double> timerMilliseconds(TimerQueryHandle query, bool wait = false);

    void finish();   // waits for the GPU; benchmarks use it to close a frame

private:
    bool buildDrawState(DrawState& state, bool indexed, std::uint32_t count, std::uint32_t first,
                        std::int32_t baseVertex, std::uint32_t instanceCount, std::uint32_t firstInstance);
    bool resolveTargets(TargetSet& out);
    void afterBackendCall(const char* operation);

    detail::CDeviceCore& core_;
    std::vector<RenderTargetViewHandle> colors_;
    DepthStencilViewHandle depth_;
    bool defaultTarget_ = false;
    std::uint32_t defaultWidth_ = 0, defaultHeight_ = 0;
    bool targetsValid_ = false;
    TargetSet targets_;
    Viewport viewport_;
    PipelineHandle pipeline_;
    struct VB { BufferHandle buffer; std::size_t offset = 0; } vertexBuffers_[kMaxVertexBuffers];
    BufferHandle indexBuffer_;
    IndexType indexType_ = IndexType::UInt32;
    std::size_t indexOffset_ = 0;
    struct UB { BufferHandle buffer; std::size_t offset = 0, size = 0; } uniformBuffers_[kMaxUniformSlots];
    struct TB { ShaderResourceViewHandle view; SamplerHandle sampler; } textures_[kMaxTextureSlots];
    TimerQueryHandle runningTimer_;
};

} // namespace rtgi::render
