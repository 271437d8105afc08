#pragma once
// Internal to the render library: what CRenderDevice and CRenderContext share.
//
// The device creates and destroys; the context records commands. Both need the backend
// driver, the validation record and the live-resource tables, so those live here rather
// than in either class. The context resolves handles through resolve(), which records
// RTGI-V-HANDLE-NULL or RTGI-V-HANDLE-STALE and gives nullptr for a handle that names
// nothing, so every caller fails the same way:
//
//     auto* t = core.resolve(texture, "texture");
//     if (!t) return;
//     core.driver().generateMips(t->rec);
//     core.checkBackend("generateMips");
//
// Not installed with the public headers; applications use CRenderDevice and CRenderContext.
#include <memory>
#include <string>

#include "render/Descriptions.h"
#include "render/IBackendDriver.h"
#include "render/Pool.h"
#include "render/Validation.h"

namespace rtgi::render::detail {

struct BufferRec { NativeId native = 0; BufferDesc desc; };
struct TextureRec { TextureRecord rec; std::string label; std::uint32_t views = 0; std::size_t bytes = 0; };
struct ViewRec { ViewRecord rec; TextureHandle texture; };
struct SamplerRec { NativeId native = 0; };
struct ProgramRec { NativeId native = 0; std::string label; bool compute = false; };
struct PipelineRec { NativeId native = 0; PipelineDesc desc; NativeId program = 0; };
struct ComputePipelineRec { NativeId native = 0; NativeId program = 0; std::string label; };
struct TimerRec { NativeId native = 0; enum State { Idle, Running, Ended } state = Idle; };

class CDeviceCore {
public:
    explicit CDeviceCore(std::unique_ptr<IBackendDriver> driver)
        : driver_(std::move(driver)), info_(driver_->info()) {}

    IBackendDriver& driver() { return *driver_; }
    const DeviceInfo& info() const { return info_; }
    CValidation& validation() { return validation_; }
    // The one swap chain a device has (its surface's); CRenderDevice::swapChain() hands it out.
    SwapChainHandle swapChain() const { return SwapChainHandle::make(1, 1); }
    // Records a BackendFailure when the driver has an error pending after `operation`.
    void checkBackend(const char* operation);

    // The live record a handle names, or nullptr after recording why there is none.
    BufferRec* resolve(BufferHandle h, const char* what) { return lookup(buffers, h, what); }
    TextureRec* resolve(TextureHandle h, const char* what) { return lookup(textures, h, what); }
    ViewRec* resolve(RenderTargetViewHandle h, const char* what) { return lookup(rtvs, h, what); }
    ViewRec* resolve(DepthStencilViewHandle h, const char* what) { return lookup(dsvs, h, what); }
    ViewRec* resolve(ShaderResourceViewHandle h, const char* what) { return lookup(srvs, h, what); }
    SamplerRec* resolve(SamplerHandle h, const char* what) { return lookup(samplers, h, what); }
    ProgramRec* resolve(ProgramHandle h, const char* what) { return lookup(programs, h, what); }
    PipelineRec* resolve(PipelineHandle h, const char* what) { return lookup(pipelines, h, what); }
    ComputePipelineRec* resolve(ComputePipelineHandle h, const char* what) { return lookup(computePipelines, h, what); }
    TimerRec* resolve(TimerQueryHandle h, const char* what) { return lookup(timers, h, what); }

    // The tables themselves, for the device's create, destroy and accounting.
    Pool<BufferHandle, BufferRec> buffers;
    Pool<TextureHandle, TextureRec> textures;
    Pool<RenderTargetViewHandle, ViewRec> rtvs;
    Pool<DepthStencilViewHandle, ViewRec> dsvs;
    Pool<ShaderResourceViewHandle, ViewRec> srvs;
    Pool<SamplerHandle, SamplerRec> samplers;
    Pool<ProgramHandle, ProgramRec> programs;
    Pool<PipelineHandle, PipelineRec> pipelines;
    Pool<ComputePipelineHandle, ComputePipelineRec> computePipelines;
    Pool<TimerQueryHandle, TimerRec> timers;

private:
    template <class H, class R>
    R* lookup(Pool<H, R>& pool, H h, const char* what) {
        if (!h.valid()) {
            validation_.fail(ValidationError::HandleNull, std::string(what) + " handle is null");
            return nullptr;
        }
        R* r = pool.get(h);
        if (!r)
            validation_.fail(ValidationError::HandleStale,
                             std::string(what) + " handle " + std::to_string(h.id) + " is stale or unknown");
        return r;
    }

    std::unique_ptr<IBackendDriver> driver_;
    DeviceInfo info_;
    CValidation validation_;
};

inline void CDeviceCore::checkBackend(const char* operation) {
    std::string err = driver_->takeError();
    if (!err.empty()) validation_.fail(ValidationError::BackendFailure, std::string(operation) + ": " + err);
}

} // namespace rtgi::render::detail
