#pragma once
// The immediate context: frames, render passes, state, draws, copies, readbacks and GPU
// timing. Get it from CRenderDevice::context().
//
//     ctx.beginRenderPass({.colors = {{.view = albedoRtv, .load = LoadAction::Clear, .clear = {0, 0, 0, 1}},
//                                     {.view = normalRtv, .load = LoadAction::Clear}},
//                          .depth = {.view = depthDsv, .load = LoadAction::Clear}});
//     ctx.setPipeline(gbufferPipeline);             // the viewport is the whole target
//     ctx.setVertexBuffer(0, vertices);
//     ctx.setIndexBuffer(indices);
//     ctx.setUniformBuffer(0, frameConstants);
//     ctx.setShaderResource(0, diffuseSrv, linearSampler);
//     ctx.drawIndexed(indexCount);
//     ctx.endRenderPass();
//
// Draws happen only inside a pass (else RTGI-V-PASS-REQUIRED); copies, readbacks, blits
// and mip generation only outside one (else RTGI-V-TRANSFER-IN-PASS). What reaches the screen
// goes through the device's swap chain, one frame at a time:
//
//     ctx.beginFrame(sc);                           // sc = device.swapChain()
//     ... passes into textures ...
//     ctx.blitToSwapChain(sc, frameTexture);        // or a pass with {.swapChain = sc}
//     ctx.readSwapChain(sc, pixels);                // optional: what will be shown
//     ctx.present(sc);
//
// Image rows are top row first everywhere here: in texture data, readbacks and the swap
// chain's readback, row 0 is the top of the picture (drawn at clip-space y = +1 and
// sampled at texture coordinate v = 1). Backends whose API counts otherwise convert.
//
// Compute runs outside passes (else RTGI-V-DISPATCH-IN-PASS), with the same uniform, texture
// and storage slots as draws:
//
//     ctx.setComputePipeline(countPipeline);        // device.createComputePipeline({.program = p})
//     ctx.setStorageBuffer(0, triangles);           // GLSL: layout(std430, binding = 0) buffer ...
//     ctx.setStorageBuffer(1, counts);
//     ctx.dispatch((triangleCount + 63) / 64);      // work groups; the shader says their size
//     ctx.readBuffer(counts, bytes);                // or draw with `counts` bound: it sees the writes
//
// Every command sees what earlier ones wrote, storage writes of draws and dispatches too:
// the backend places whatever barriers its API needs, as a D3D11 driver does.
//
// State persists between draws until changed (across passes too). Handles are resolved at
// draw time, so a resource destroyed while still bound makes the next draw fail
// validation (RTGI-V-HANDLE-STALE) rather than draw garbage.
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

    // A frame on the swap chain: begin, passes and transfers, present. The swap chain's
    // back buffer is drawn, blitted and read only between the two (else RTGI-V-FRAME-STATE).
    void beginFrame(SwapChainHandle swapChain);
    void present(SwapChainHandle swapChain);
    bool insideFrame() const { return inFrame_; }

    // Up to kMaxRenderTargets colour attachments and an optional depth attachment, all the
    // same size, or the swap chain alone. The viewport becomes the whole target.
    void beginRenderPass(const RenderPassDesc& pass);
    void endRenderPass();
    bool insideRenderPass() const { return inPass_; }
    // Inside a pass; width/height 0 mean the pass's size. Lasts until the pass ends.
    void setViewport(const Viewport& viewport);

    void setPipeline(PipelineHandle pipeline);
    void setVertexBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset = 0);
    void setIndexBuffer(BufferHandle buffer, IndexType type = IndexType::UInt32, std::size_t offset = 0);
    // size 0: from offset to the buffer's end.
    void setUniformBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset = 0, std::size_t size = 0);
    // A null view empties the slot; a null sampler uses linear filtering, clamp to edge.
    void setShaderResource(std::uint32_t slot, ShaderResourceViewHandle view, SamplerHandle sampler = {});
    // A buffer made with Bind::Storage, read and written by every stage through `slot`; a null
    // buffer empties the slot. size 0: from offset to the buffer's end. The offset must be a
    // multiple of DeviceLimits::storageBufferOffsetAlignment (RTGI-V-STORAGE-ALIGNMENT).
    void setStorageBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset = 0, std::size_t size = 0);
    void setComputePipeline(ComputePipelineHandle pipeline);

    void updateBuffer(BufferHandle buffer, const void* data, std::size_t size, std::size_t offset = 0);
    // Replaces one mip level; data is tightly packed in the texture's format, top row first.
    void updateTexture(TextureHandle texture, const void* data, std::uint32_t mip = 0);
    void generateMips(TextureHandle texture);

    void draw(std::uint32_t vertexCount, std::uint32_t firstVertex = 0,
              std::uint32_t instanceCount = 1, std::uint32_t firstInstance = 0);
    void drawIndexed(std::uint32_t indexCount, std::uint32_t firstIndex = 0, std::int32_t baseVertex = 0,
                     std::uint32_t instanceCount = 1, std::uint32_t firstInstance = 0);

    // groupsX * groupsY * groupsZ work groups of the compute pipeline's shader, outside passes.
    void dispatch(std::uint32_t groupsX, std::uint32_t groupsY = 1, std::uint32_t groupsZ = 1);

    void copyTexture(TextureHandle dst, TextureHandle src);
    // Synchronous readback, top row first (rect.y counts from the top). Returns false (and
    // records why) on a bad request.
    bool readPixels(TextureHandle texture, std::vector<std::byte>& out, ReadFormat format = ReadFormat::RGBA8,
                    const Rect& rect = {}, std::uint32_t mip = 0);
    // Synchronous readback of a buffer's bytes (size 0: from offset to the end), after every
    // earlier command's writes. Returns false (and records why) on a bad request.
    bool readBuffer(BufferHandle buffer, std::vector<std::byte>& out, std::size_t offset = 0, std::size_t size = 0);
    // The swap chain's current back buffer, RGBA8, top row first, swapChainSize() large.
    bool readSwapChain(SwapChainHandle swapChain, std::vector<std::byte>& outRGBA8);
    // Copies a colour texture into the swap chain's back buffer, scaled to its size.
    void blitToSwapChain(SwapChainHandle swapChain, TextureHandle texture);

    // GPU timing: begin/end bracket work; the result arrives some frames later.
    void beginTimer(TimerQueryHandle query);
    void endTimer(TimerQueryHandle query);
    // Milliseconds, or nothing while the GPU is still busy (wait = true blocks).
    std::optional<double> timerMilliseconds(TimerQueryHandle query, bool wait = false);

    void finish();   // waits for the GPU; benchmarks use it to close a frame

private:
    bool buildDrawState(DrawState& state, bool indexed, std::uint32_t count, std::uint32_t first,
                        std::int32_t baseVertex, std::uint32_t instanceCount, std::uint32_t firstInstance);
    // The uniform, texture and storage slots; `targets` (or null) are the pass's, which a
    // sampled texture may not be.
    bool resolveBindings(ShaderBindings& out, const TargetSet* targets);
    bool resolvePass(const RenderPassDesc& pass, RenderPassRecord& out);
    bool resolveTargets(TargetSet& out);
    bool outsidePass(const char* operation);
    bool swapChainInFrame(SwapChainHandle swapChain, const char* operation);
    void afterBackendCall(const char* operation);

    detail::CDeviceCore& core_;
    bool inFrame_ = false;
    bool inPass_ = false;
    bool passOnSwapChain_ = false;
    std::vector<RenderTargetViewHandle> colors_;   // the pass's views, re-resolved per draw
    DepthStencilViewHandle depth_;
    TargetSet targets_;
    PipelineHandle pipeline_;
    struct VB { BufferHandle buffer; std::size_t offset = 0; } vertexBuffers_[kMaxVertexBuffers];
    BufferHandle indexBuffer_;
    IndexType indexType_ = IndexType::UInt32;
    std::size_t indexOffset_ = 0;
    struct UB { BufferHandle buffer; std::size_t offset = 0, size = 0; } uniformBuffers_[kMaxUniformSlots];
    struct TB { ShaderResourceViewHandle view; SamplerHandle sampler; } textures_[kMaxTextureSlots];
    UB storageBuffers_[kMaxStorageSlots];
    ComputePipelineHandle computePipeline_;
    TimerQueryHandle runningTimer_;
};

} // namespace rtgi::render
