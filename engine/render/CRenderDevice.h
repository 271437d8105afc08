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
// in validation(). The device counts what it holds (stats(), liveTextures()) so tests
// can assert that a configuration allocates exactly what it needs.
#include <memory>
#include <string>
#include <vector>

#include "render/Descriptions.h"
#include "render/IBackendDriver.h"
#include "render/Pool.h"
#include "render/Validation.h"

namespace rtgi::render {

class CRenderContext;

struct ResourceStats {
    std::size_t buffers = 0, bufferBytes = 0;
    std::size_t textures = 0, textureBytes = 0;
    std::size_t views = 0, samplers = 0, programs = 0, pipelines = 0, timerQueries = 0;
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

    DeviceInfo info() const { return info_; }
    CRenderContext& context() { return *context_; }
    CValidation& validation() { return validation_; }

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
    PipelineHandle createPipeline(const PipelineDesc& desc);
    void destroyPipeline(PipelineHandle h);
    TimerQueryHandle createTimerQuery();
    void destroyTimerQuery(TimerQueryHandle h);

    // The swap chain the backend made for its surface: a window's back buffers, or headless an
    // off-screen image of the surface's size. Frames and passes onto it: CRenderContext.
    SwapChainHandle swapChain() const { return SwapChainHandle::make(1, 1); }
    // Its back buffer's size now (a window's follows the window); 0x0 for another handle.
    SwapChainRecord swapChainSize(SwapChainHandle h);

    // Size and format of a live texture, or nothing for a stale handle.
    const TextureRecord* texture(TextureHandle h) const;

    ResourceStats stats() const;
    std::vector<LiveTexture> liveTextures() const;

private:
    friend class CRenderContext;
    struct BufferRec { NativeId native = 0; BufferDesc desc; };
    struct TextureRec { TextureRecord rec; std::string label; std::uint32_t views = 0; std::size_t bytes = 0; };
    struct ViewRec { ViewRecord rec; TextureHandle texture; };
    struct SamplerRec { NativeId native = 0; };
    struct ProgramRec { NativeId native = 0; std::string label; };
    struct PipelineRec { NativeId native = 0; PipelineDesc desc; NativeId program = 0; };
    struct TimerRec { NativeId native = 0; enum State { Idle, Running, Ended } state = Idle; };

    template <class H, class R> R* lookup(Pool<H, R>& pool, H h, const char* what);
    template <class HandleT>
    HandleT createView(ViewKind kind, Pool<HandleT, ViewRec>& pool, TextureHandle texture,
                       std::uint32_t firstMip, std::uint32_t mipCount);
    template <class HandleT> void destroyView(ViewKind kind, Pool<HandleT, ViewRec>& pool, HandleT h);
    void checkBackend(const char* operation);

    std::unique_ptr<IBackendDriver> driver_;
    DeviceInfo info_;
    CValidation validation_;
    Pool<BufferHandle, BufferRec> buffers_;
    Pool<TextureHandle, TextureRec> textures_;
    Pool<RenderTargetViewHandle, ViewRec> rtvs_;
    Pool<DepthStencilViewHandle, ViewRec> dsvs_;
    Pool<ShaderResourceViewHandle, ViewRec> srvs_;
    Pool<SamplerHandle, SamplerRec> samplers_;
    Pool<ProgramHandle, ProgramRec> programs_;
    Pool<PipelineHandle, PipelineRec> pipelines_;
    Pool<TimerQueryHandle, TimerRec> timers_;
    std::unique_ptr<CRenderContext> context_;
};

} // namespace rtgi::render
