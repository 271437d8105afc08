#include "render/CRenderDevice.h"

#include <algorithm>

#include "render/CRenderContext.h"
#include "render/DeviceCore.h"
#include "render/ValidateDesc.h"

namespace rtgi::render {
using detail::CDeviceCore;
using detail::ViewRec;

namespace {

std::string describe(const std::string& label, const char* kind) {
    return label.empty() ? std::string(kind) : std::string(kind) + " '" + label + "'";
}

std::size_t textureBytes(const TextureRecord& t) {
    std::size_t bytes = 0;
    std::uint32_t w = t.width, h = t.height;
    for (std::uint32_t m = 0; m < t.mipLevels; ++m) {
        bytes += std::size_t(w) * h * bytesPerTexel(t.format);
        w = std::max(1u, w / 2);
        h = std::max(1u, h / 2);
    }
    return bytes;
}

// Adds a record made from the backend object `native`; when the table is full the
// object is released again and an invalid handle comes back.
template <class H, class R, class Release>
H addOrRelease(CDeviceCore& core, Pool<H, R>& pool, R record, Release release, const char* what) {
    H h = pool.add(std::move(record));
    if (!h) {
        release();
        core.validation().fail(ValidationError::PoolExhausted, std::string("too many live ") + what);
    }
    return h;
}

template <class HandleT>
HandleT createView(CDeviceCore& core, ViewKind kind, Pool<HandleT, ViewRec>& pool, TextureHandle texture,
                   std::uint32_t firstMip, std::uint32_t mipCount) {
    auto* t = core.resolve(texture, "view's texture");
    if (!t) return {};
    const std::string name = describe(t->label, "texture");
    if (!validateViewDesc(kind, t->rec, name, firstMip, mipCount, core.validation())) return {};
    if (mipCount == 0) mipCount = t->rec.mipLevels - firstMip;
    ViewRec v;
    v.texture = texture;
    v.rec.texture = t->rec;
    v.rec.firstMip = firstMip;
    v.rec.mipCount = mipCount;
    HandleT h = pool.add(v);
    if (!h) {
        core.validation().fail(ValidationError::PoolExhausted, "too many live views");
        return {};
    }
    auto* stored = pool.get(h);
    stored->rec.handleId = h.id;   // framebuffer caches key on this, never on native names (APIs reuse them)
    stored->rec.native = core.driver().createView(kind, stored->rec);
    core.checkBackend("createView");
    if (!stored->rec.native) {
        pool.remove(h);
        core.validation().fail(ValidationError::BackendFailure, name + ": backend could not create the view");
        return {};
    }
    ++t->views;
    return h;
}

template <class HandleT>
void destroyView(CDeviceCore& core, ViewKind kind, Pool<HandleT, ViewRec>& pool, HandleT h) {
    auto* v = core.resolve(h, "view");
    if (!v) return;
    core.driver().destroyView(kind, v->rec);
    if (auto* t = core.textures.get(v->texture)) --t->views;
    pool.remove(h);
}

} // namespace

CRenderDevice::CRenderDevice(std::unique_ptr<IBackendDriver> driver)
    : core_(std::make_unique<CDeviceCore>(std::move(driver))), context_(std::make_unique<CRenderContext>(*core_)) {}

CRenderDevice::~CRenderDevice() {
    context_.reset();
    // Release in dependency order so the driver never sees a view outlive its texture.
    IBackendDriver& d = core_->driver();
    core_->pipelines.forEach([&](auto, auto& r) { d.destroyPipeline(r.native); });
    core_->computePipelines.forEach([&](auto, auto& r) { d.destroyComputePipeline(r.native); });
    core_->programs.forEach([&](auto, auto& r) { d.destroyProgram(r.native); });
    core_->rtvs.forEach([&](auto, auto& r) { d.destroyView(ViewKind::RenderTarget, r.rec); });
    core_->dsvs.forEach([&](auto, auto& r) { d.destroyView(ViewKind::DepthStencil, r.rec); });
    core_->srvs.forEach([&](auto, auto& r) { d.destroyView(ViewKind::ShaderResource, r.rec); });
    core_->textures.forEach([&](auto, auto& r) { d.destroyTexture(r.rec.native); });
    core_->buffers.forEach([&](auto, auto& r) { d.destroyBuffer(r.native); });
    core_->samplers.forEach([&](auto, auto& r) { d.destroySampler(r.native); });
    core_->timers.forEach([&](auto, auto& r) { d.destroyTimerQuery(r.native); });
}

DeviceInfo CRenderDevice::info() const { return core_->info(); }
CValidation& CRenderDevice::validation() { return core_->validation(); }

// ---- buffers -------------------------------------------------------------------------

BufferHandle CRenderDevice::createBuffer(const BufferDesc& in) {
    if (!validateBufferDesc(in, core_->validation())) return {};
    BufferDesc desc = in;
    desc.bind = bufferBindFlags(in);
    NativeId native = core_->driver().createBuffer(desc);
    core_->checkBackend("createBuffer");
    if (!native) {
        core_->validation().fail(ValidationError::BackendFailure, describe(desc.label, "buffer") + ": backend could not create it");
        return {};
    }
    desc.initialData = nullptr;
    return addOrRelease(*core_, core_->buffers, {native, std::move(desc)},
                        [&] { core_->driver().destroyBuffer(native); }, "buffers");
}

void CRenderDevice::destroyBuffer(BufferHandle h) {
    if (auto* r = core_->resolve(h, "buffer")) {
        core_->driver().destroyBuffer(r->native);
        core_->buffers.remove(h);
    }
}

// ---- textures ------------------------------------------------------------------------

TextureHandle CRenderDevice::createTexture(const TextureDesc& desc) {
    if (!validateTextureDesc(desc, core_->info().limits, core_->validation())) return {};
    TextureRecord rec = describeTexture(desc);
    rec.native = core_->driver().createTexture(desc, rec);
    core_->checkBackend("createTexture");
    if (!rec.native) {
        core_->validation().fail(ValidationError::BackendFailure, describe(desc.label, "texture") + ": backend could not create it");
        return {};
    }
    return addOrRelease(*core_, core_->textures, {rec, desc.label, 0, textureBytes(rec)},
                        [&] { core_->driver().destroyTexture(rec.native); }, "textures");
}

void CRenderDevice::destroyTexture(TextureHandle h) {
    auto* r = core_->resolve(h, "texture");
    if (!r) return;
    if (r->views) {
        core_->validation().fail(ValidationError::TextureHasViews, describe(r->label, "texture") + " still has " +
                                                                       std::to_string(r->views) + " live views");
        return;
    }
    core_->driver().destroyTexture(r->rec.native);
    core_->textures.remove(h);
}

SwapChainHandle CRenderDevice::swapChain() const { return core_->swapChain(); }

SwapChainRecord CRenderDevice::swapChainSize(SwapChainHandle h) {
    return h == swapChain() ? core_->driver().swapChain() : SwapChainRecord{};
}

const TextureRecord* CRenderDevice::texture(TextureHandle h) const {
    const auto* r = core_->textures.get(h);
    return r ? &r->rec : nullptr;
}

RenderTargetViewHandle CRenderDevice::createRenderTargetView(const RenderTargetViewDesc& d) {
    return createView(*core_, ViewKind::RenderTarget, core_->rtvs, d.texture, d.mipLevel, 1);
}
void CRenderDevice::destroyRenderTargetView(RenderTargetViewHandle h) {
    destroyView(*core_, ViewKind::RenderTarget, core_->rtvs, h);
}
DepthStencilViewHandle CRenderDevice::createDepthStencilView(const DepthStencilViewDesc& d) {
    return createView(*core_, ViewKind::DepthStencil, core_->dsvs, d.texture, 0, 1);
}
void CRenderDevice::destroyDepthStencilView(DepthStencilViewHandle h) {
    destroyView(*core_, ViewKind::DepthStencil, core_->dsvs, h);
}
ShaderResourceViewHandle CRenderDevice::createShaderResourceView(const ShaderResourceViewDesc& d) {
    return createView(*core_, ViewKind::ShaderResource, core_->srvs, d.texture, d.firstMip, d.mipCount);
}
void CRenderDevice::destroyShaderResourceView(ShaderResourceViewHandle h) {
    destroyView(*core_, ViewKind::ShaderResource, core_->srvs, h);
}

// ---- samplers, programs, pipelines, timers -------------------------------------------

SamplerHandle CRenderDevice::createSampler(const SamplerDesc& desc) {
    if (!validateSamplerDesc(desc, core_->validation())) return {};
    NativeId native = core_->driver().createSampler(desc);
    core_->checkBackend("createSampler");
    if (!native) {
        core_->validation().fail(ValidationError::BackendFailure, describe(desc.label, "sampler") + ": backend failed");
        return {};
    }
    return addOrRelease(*core_, core_->samplers, {native}, [&] { core_->driver().destroySampler(native); }, "samplers");
}

void CRenderDevice::destroySampler(SamplerHandle h) {
    if (auto* r = core_->resolve(h, "sampler")) {
        core_->driver().destroySampler(r->native);
        core_->samplers.remove(h);
    }
}

ProgramHandle CRenderDevice::createProgram(const ProgramDesc& desc) {
    if (!validateProgramDesc(desc, core_->validation())) return {};
    std::string log;
    NativeId native = core_->driver().createProgram(desc, log);
    core_->checkBackend("createProgram");
    if (!native) {
        core_->validation().fail(ValidationError::ProgramCompile, describe(desc.label, "program") + " failed to build:\n" + log);
        return {};
    }
    return addOrRelease(*core_, core_->programs, {native, desc.label, !desc.computeSource.empty()},
                        [&] { core_->driver().destroyProgram(native); }, "programs");
}

void CRenderDevice::destroyProgram(ProgramHandle h) {
    if (auto* r = core_->resolve(h, "program")) {
        core_->driver().destroyProgram(r->native);
        core_->programs.remove(h);
    }
}

PipelineHandle CRenderDevice::createPipeline(const PipelineDesc& desc) {
    if (!validatePipelineDesc(desc, core_->validation())) return {};
    auto* program = core_->resolve(desc.program, "pipeline's program");
    if (!program) return {};
    if (program->compute) {
        core_->validation().fail(ValidationError::PipelineProgramKind,
                                 describe(desc.label, "pipeline") + ": " + describe(program->label, "program") +
                                     " is a compute program (use createComputePipeline)");
        return {};
    }
    NativeId native = core_->driver().createPipeline(desc, program->native);
    core_->checkBackend("createPipeline");
    if (!native) {
        core_->validation().fail(ValidationError::BackendFailure, describe(desc.label, "pipeline") + ": backend failed");
        return {};
    }
    return addOrRelease(*core_, core_->pipelines, {native, desc, program->native},
                        [&] { core_->driver().destroyPipeline(native); }, "pipelines");
}

void CRenderDevice::destroyPipeline(PipelineHandle h) {
    if (auto* r = core_->resolve(h, "pipeline")) {
        core_->driver().destroyPipeline(r->native);
        core_->pipelines.remove(h);
    }
}

ComputePipelineHandle CRenderDevice::createComputePipeline(const ComputePipelineDesc& desc) {
    if (!validateComputePipelineDesc(desc, core_->validation())) return {};
    auto* program = core_->resolve(desc.program, "compute pipeline's program");
    if (!program) return {};
    if (!program->compute) {
        core_->validation().fail(ValidationError::PipelineProgramKind,
                                 describe(desc.label, "compute pipeline") + ": " + describe(program->label, "program") +
                                     " has no compute source");
        return {};
    }
    NativeId native = core_->driver().createComputePipeline(desc, program->native);
    core_->checkBackend("createComputePipeline");
    if (!native) {
        core_->validation().fail(ValidationError::BackendFailure, describe(desc.label, "compute pipeline") + ": backend failed");
        return {};
    }
    return addOrRelease(*core_, core_->computePipelines, {native, program->native, desc.label},
                        [&] { core_->driver().destroyComputePipeline(native); }, "compute pipelines");
}

void CRenderDevice::destroyComputePipeline(ComputePipelineHandle h) {
    if (auto* r = core_->resolve(h, "compute pipeline")) {
        core_->driver().destroyComputePipeline(r->native);
        core_->computePipelines.remove(h);
    }
}

TimerQueryHandle CRenderDevice::createTimerQuery() {
    NativeId native = core_->driver().createTimerQuery();
    core_->checkBackend("createTimerQuery");
    if (!native) {
        core_->validation().fail(ValidationError::BackendFailure, "timer query: backend failed");
        return {};
    }
    return addOrRelease(*core_, core_->timers, {native}, [&] { core_->driver().destroyTimerQuery(native); },
                        "timer queries");
}

void CRenderDevice::destroyTimerQuery(TimerQueryHandle h) {
    if (auto* r = core_->resolve(h, "timer query")) {
        core_->driver().destroyTimerQuery(r->native);
        core_->timers.remove(h);
    }
}

// ---- accounting ----------------------------------------------------------------------

ResourceStats CRenderDevice::stats() const {
    ResourceStats s;
    core_->buffers.forEach([&](auto, auto& r) { ++s.buffers; s.bufferBytes += r.desc.size; });
    core_->textures.forEach([&](auto, auto& r) { ++s.textures; s.textureBytes += r.bytes; });
    s.views = core_->rtvs.live() + core_->dsvs.live() + core_->srvs.live();
    s.samplers = core_->samplers.live();
    s.programs = core_->programs.live();
    s.pipelines = core_->pipelines.live();
    s.computePipelines = core_->computePipelines.live();
    s.timerQueries = core_->timers.live();
    return s;
}

std::vector<LiveTexture> CRenderDevice::liveTextures() const {
    std::vector<LiveTexture> out;
    core_->textures.forEach([&](auto, auto& r) {
        out.push_back({r.label, r.rec.width, r.rec.height, r.rec.mipLevels, r.rec.format, r.bytes});
    });
    std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.label < b.label; });
    return out;
}

} // namespace rtgi::render
