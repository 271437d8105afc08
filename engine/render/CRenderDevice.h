#pragma once
// The rendering device: creates and destroys GPU resources, Direct3D 11 in spirit.
//
// A device wraps one backend driver (GL, null; see BackendRegistry.h) and puts the
// validation layer in front of it. Everything it creates is named by a typed handle;
// the device owns the resource until destroy*() is called, or until the device dies.
//
//     CRenderDevice& dev = backend.device();
//     auto tex = dev.createTexture({.width = 512, .height = 512, .format = Format::RGBA16F,
//                                   .bind = Bind::RenderTarget | Bind::ShaderResource});
//     auto rtv = dev.createRenderTargetView({.texture = tex});
//     CRenderContext& ctx = dev.context();
//     ctx.beginRenderPass({.colors = {{.view = rtv, .load = LoadAction::Clear}}});
//     ...
//     ctx.endRenderPass();
//     dev.destroyRenderTargetView(rtv);
//     dev.destroyTexture(tex);      // views first, or RTGI-V-TEXTURE-HAS-VIEWS
//
// A failed create returns an invalid handle (test with `if (!h)`) and records its id
// in validation(). The checks themselves are the validate*Desc functions of
// ValidateDesc.h, which run before the backend is called. The device counts what it holds (stats(), liveTextures()) so tests
// can assert that a configuration allocates exactly what it needs.
#include <memory>
#include <string>
#include <vector>

#include "render/Descriptions.h"
#include "render/IBackendDriver.h"
#include "render/Validation.h"

namespace rtgi::render {

class CRenderContext;
namespace detail { class CDeviceCore; }

struct ResourceStats {
    std::size_t buffers = 0, bufferBytes = 0;
    std::size_t textures = 0, textureBytes = 0;
    std::size_t views = 0, samplers = 0, programs = 0, pipelines = 0, computePipelines = 0, timerQueries = 0;
};

struct LiveTexture {
    std::string label;
    std::uint32_t width = 0, height = 0, mipLevels = 1;
    Format format = Format::RGBA8;
    std::size_t bytes = 0;
};

class CRenderDevice {
public:
    explicit CRenderDevice(std::unique_ptr<IBackendDriver> driver);
    ~CRenderDevice();
    CRenderDevice(const CRenderDevice&) = delete;
    CRenderDevice& operator=(const CRenderDevice&) = delete;

    DeviceInfo info() const;
    CRenderContext& context() { return *context_; }
    CValidation& validation();

    BufferHandle createBuffer(const BufferDesc& desc);
    void destroyBuffer(BufferHandle h);
    TextureHandle createTexture(const TextureDesc& desc);
    void destroyTexture(TextureHandle h);
    RenderTargetViewHandle createRenderTargetView(const RenderTargetViewDesc& desc);
    void destroyRenderTargetView(RenderTargetViewHandle h);
    DepthStencilViewHandle createDepthStencilView(const DepthStencilViewDesc& desc);
    void destroyDepthStencilView(DepthStencilViewHandle h);
    ShaderResourceViewHandle createShaderResourceView(const ShaderResourceViewDesc& desc);
    void destroyShaderResourceView(ShaderResourceViewHandle h);
    SamplerHandle createSampler(const SamplerDesc& desc);
    void destroySampler(SamplerHandle h);
    // A compile or link failure logs the driver's messages as "file:line: message".
    ProgramHandle createProgram(const ProgramDesc& desc);
    void destroyProgram(ProgramHandle h);
    PipelineHandle createPipeline(const PipelineDesc& desc);          // of a graphics program
    void destroyPipeline(PipelineHandle h);
    ComputePipelineHandle createComputePipeline(const ComputePipelineDesc& desc);   // of a compute program
    void destroyComputePipeline(ComputePipelineHandle h);
    TimerQueryHandle createTimerQuery();
    void destroyTimerQuery(TimerQueryHandle h);

    // The swap chain the backend made for its surface: a window's back buffers, or headless an
    // off-screen image of the surface's size. Frames and passes onto it: CRenderContext.
    SwapChainHandle swapChain() const;
    // Its back buffer's size now (a window's follows the window); 0x0 for another handle.
    SwapChainRecord swapChainSize(SwapChainHandle h);

    // Size and format of a live texture, or nothing for a stale handle.
    const TextureRecord* texture(TextureHandle h) const;

    ResourceStats stats() const;
    std::vector<LiveTexture> liveTextures() const;

private:
    // Driver, validation record and resource tables, shared with the context (DeviceCore.h).
    std::unique_ptr<detail::CDeviceCore> core_;
    std::unique_ptr<CRenderContext> context_;
};

} // namespace rtgi::render
