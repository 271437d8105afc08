#include "render/CRenderDevice.h"

#include <algorithm>
#include <bit>

#include "render/CRenderContext.h"

namespace rtgi::render {
namespace {

std::string describe(const std::string& label, const char* kind) {
    return label.empty() ? std::string(kind) : std::string(kind) + " '" + label + "'";
}

std::uint32_t fullMipCount(std::uint32_t w, std::uint32_t h) {
    return std::uint32_t(std::bit_width(std::max(w, h)));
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

} // namespace

CRenderDevice::CRenderDevice(std::unique_ptr<IBackendDriver> driver)
    : driver_(std::move(driver)), info_(driver_->info()),
      context_(std::make_unique<CRenderContext>(*this)) {}

CRenderDevice::~CRenderDevice() {
    // Release in dependency order so the driver never sees a view outlive its texture.
    pipelines_.forEach([&](auto, auto& r) { driver_->destroyPipeline(r.native); });
    programs_.forEach([&](auto, auto& r) { driver_->destroyProgram(r.native); });
    rtvs_.forEach([&](auto, auto& r) { driver_->destroyView(ViewKind::RenderTarget, r.rec); });
    dsvs_.forEach([&](auto, auto& r) { driver_->destroyView(ViewKind::DepthStencil, r.rec); });
    srvs_.forEach([&](auto, auto& r) { driver_->destroyView(ViewKind::ShaderResource, r.rec); });
    textures_.forEach([&](auto, auto& r) { driver_->destroyTexture(r.rec.native); });
    buffers_.forEach([&](auto, auto& r) { driver_->destroyBuffer(r.native); });
    samplers_.forEach([&](auto, auto& r) { driver_->destroySampler(r.native); });
    timers_.forEach([&](auto, auto& r) { driver_->destroyTimerQuery(r.native); });
}

template <class H, class R>
R* CRenderDevice::lookup(Pool<H, R>& pool, H h, const char* what) {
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

SwapChainRecord CRenderDevice::swapChainSize(SwapChainHandle h) {
    return h == swapChain() ? driver_->swapChain() : SwapChainRecord{};
}

void CRenderDevice::checkBackend(const char* operation) {
    std::string err = driver_->takeError();
    if (!err.empty()) validation_.fail(ValidationError::BackendFailure, std::string(operation) + ": " + err);
}

// ---- buffers -------------------------------------------------------------------------

BufferHandle CRenderDevice::createBuffer(const BufferDesc& in) {
    BufferDesc desc = in;
    if (desc.bind == 0) desc.bind = Bind::Vertex;
    if (desc.size == 0) {
        validation_.fail(ValidationError::BufferSizeZero, describe(desc.label, "buffer") + " has size 0");
        return {};
    }
    if (desc.bind & ~(Bind::Vertex | Bind::Index | Bind::Uniform)) {
        validation_.fail(ValidationError::BufferBindMissing, describe(desc.label, "buffer") + " has texture bind flags");
        return {};
    }
    NativeId native = driver_->createBuffer(desc);
    checkBackend("createBuffer");
    if (!native) {
        validation_.fail(ValidationError::BackendFailure, describe(desc.label, "buffer") + ": backend could not create it");
        return {};
    }
    desc.initialData = nullptr;
    BufferHandle h = buffers_.add({native, std::move(desc)});
    if (!h) {
        driver_->destroyBuffer(native);
        validation_.fail(ValidationError::PoolExhausted, "too many live buffers");
    }
    return h;
}

void CRenderDevice::destroyBuffer(BufferHandle h) {
    if (auto* r = lookup(buffers_, h, "buffer")) {
        driver_->destroyBuffer(r->native);
        buffers_.remove(h);
    }
}

// ---- textures ------------------------------------------------------------------------

TextureHandle CRenderDevice::createTexture(const TextureDesc& desc) {
    const std::string name = describe(desc.label, "texture");
    if (desc.width == 0 || desc.height == 0 || desc.width > info_.limits.maxTextureSize ||
        desc.height > info_.limits.maxTextureSize) {
        validation_.fail(ValidationError::TextureSize, name + " size " + std::to_string(desc.width) + "x" +
                                                           std::to_string(desc.height) + " is outside 1.." +
                                                           std::to_string(info_.limits.maxTextureSize));
        return {};
    }
    if (desc.format >= Format::Count) {
        validation_.fail(ValidationError::TextureFormat, name + " has an unknown format");
        return {};
    }
    TextureRecord rec;
    rec.width = desc.width;
    rec.height = desc.height;
    rec.format = resolve(desc.format);
    rec.bind = desc.bind == 0 ? std::uint32_t(Bind::ShaderResource) : desc.bind;
    const std::uint32_t full = fullMipCount(desc.width, desc.height);
    rec.mipLevels = desc.mipLevels == 0 ? 1 : desc.mipLevels == kFullMipChain ? full : desc.mipLevels;
    if (rec.mipLevels > full) {
        validation_.fail(ValidationError::TextureMipLevels, name + " asks for " + std::to_string(rec.mipLevels) +
                                                                " mip levels; at most " + std::to_string(full));
        return {};
    }
    if (rec.bind & (Bind::Vertex | Bind::Index | Bind::Uniform)) {
        validation_.fail(ValidationError::TextureBindMissing, name + " has buffer bind flags");
        return {};
    }
    const bool depth = isDepthFormat(rec.format);
    if ((depth && (rec.bind & Bind::RenderTarget)) || (!depth && (rec.bind & Bind::DepthStencil))) {
        validation_.fail(ValidationError::ViewFormatMismatch,
                         name + ": format " + std::string(toString(rec.format)) + " cannot be bound as " +
                             (depth ? "a render target" : "a depth target"));
        return {};
    }
    rec.native = driver_->createTexture(desc, rec);
    checkBackend("createTexture");
    if (!rec.native) {
        validation_.fail(ValidationError::BackendFailure, name + ": backend could not create it");
        return {};
    }
    TextureHandle h = textures_.add({rec, desc.label, 0, textureBytes(rec)});
    if (!h) {
        driver_->destroyTexture(rec.native);
        validation_.fail(ValidationError::PoolExhausted, "too many live textures");
    }
    return h;
}

void CRenderDevice::destroyTexture(TextureHandle h) {
    auto* r = lookup(textures_, h, "texture");
    if (!r) return;
    if (r->views) {
        validation_.fail(ValidationError::TextureHasViews, describe(r->label, "texture") + " still has " +
                                                               std::to_string(r->views) + " live views");
        return;
    }
    driver_->destroyTexture(r->rec.native);
    textures_.remove(h);
}

const TextureRecord* CRenderDevice::texture(TextureHandle h) const {
    const auto* r = textures_.get(h);
    return r ? &r->rec : nullptr;
}

template <class HandleT>
HandleT CRenderDevice::createView(ViewKind kind, Pool<HandleT, ViewRec>& pool, TextureHandle texture,
                                  std::uint32_t firstMip, std::uint32_t mipCount) {
    auto* t = lookup(textures_, texture, "view's texture");
    if (!t) return {};
    const std::string name = describe(t->label, "texture");
    const bool depth = isDepthFormat(t->rec.format);
    const std::uint32_t needed = kind == ViewKind::RenderTarget   ? std::uint32_t(Bind::RenderTarget)
                                 : kind == ViewKind::DepthStencil ? std::uint32_t(Bind::DepthStencil)
                                                                  : std::uint32_t(Bind::ShaderResource);
    if ((kind == ViewKind::RenderTarget && depth) || (kind == ViewKind::DepthStencil && !depth)) {
        validation_.fail(ValidationError::ViewFormatMismatch,
                         std::string(kind == ViewKind::RenderTarget ? "render-target" : "depth-stencil") +
                             " view of " + name + " with format " + std::string(toString(t->rec.format)));
        return {};
    }
    if (!(t->rec.bind & needed)) {
        validation_.fail(ValidationError::TextureBindMissing, name + " was not created with the bind flag this view needs");
        return {};
    }
    if (mipCount == 0) mipCount = t->rec.mipLevels - std::min(firstMip, t->rec.mipLevels);
    if (firstMip >= t->rec.mipLevels || firstMip + mipCount > t->rec.mipLevels) {
        validation_.fail(ValidationError::ViewMipRange, name + ": mip range outside its " +
                                                            std::to_string(t->rec.mipLevels) + " levels");
        return {};
    }
    ViewRec v;
    v.texture = texture;
    v.rec.texture = t->rec;
    v.rec.firstMip = firstMip;
    v.rec.mipCount = mipCount;
    HandleT h = pool.add(v);
    if (!h) {
        validation_.fail(ValidationError::PoolExhausted, "too many live views");
        return {};
    }
    auto* stored = pool.get(h);
    stored->rec.handleId = h.id;   // framebuffer caches key on this, never on native names (APIs reuse them)
    stored->rec.native = driver_->createView(kind, stored->rec);
    checkBackend("createView");
    if (!stored->rec.native) {
        pool.remove(h);
        validation_.fail(ValidationError::BackendFailure, name + ": backend could not create the view");
        return {};
    }
    ++t->views;
    return h;
}

template <class HandleT>
void CRenderDevice::destroyView(ViewKind kind, Pool<HandleT, ViewRec>& pool, HandleT h) {
    auto* v = lookup(pool, h, "view");
    if (!v) return;
    driver_->destroyView(kind, v->rec);
    if (auto* t = textures_.get(v->texture)) --t->views;
    pool.remove(h);
}

RenderTargetViewHandle CRenderDevice::createRenderTargetView(const RenderTargetViewDesc& d) {
    return createView(ViewKind::RenderTarget, rtvs_, d.texture, d.mipLevel, 1);
}
void CRenderDevice::destroyRenderTargetView(RenderTargetViewHandle h) { destroyView(ViewKind::RenderTarget, rtvs_, h); }
DepthStencilViewHandle CRenderDevice::createDepthStencilView(const DepthStencilViewDesc& d) {
    return createView(ViewKind::DepthStencil, dsvs_, d.texture, 0, 1);
}
void CRenderDevice::destroyDepthStencilView(DepthStencilViewHandle h) { destroyView(ViewKind::DepthStencil, dsvs_, h); }
ShaderResourceViewHandle CRenderDevice::createShaderResourceView(const ShaderResourceViewDesc& d) {
    return createView(ViewKind::ShaderResource, srvs_, d.texture, d.firstMip, d.mipCount);
}
void CRenderDevice::destroyShaderResourceView(ShaderResourceViewHandle h) {
    destroyView(ViewKind::ShaderResource, srvs_, h);
}

// ---- samplers, programs, pipelines, timers -------------------------------------------

SamplerHandle CRenderDevice::createSampler(const SamplerDesc& desc) {
    NativeId native = driver_->createSampler(desc);
    checkBackend("createSampler");
    if (!native) {
        validation_.fail(ValidationError::BackendFailure, describe(desc.label, "sampler") + ": backend failed");
        return {};
    }
    SamplerHandle h = samplers_.add({native});
    if (!h) {
        driver_->destroySampler(native);
        validation_.fail(ValidationError::PoolExhausted, "too many live samplers");
    }
    return h;
}

void CRenderDevice::destroySampler(SamplerHandle h) {
    if (auto* r = lookup(samplers_, h, "sampler")) {
        driver_->destroySampler(r->native);
        samplers_.remove(h);
    }
}

ProgramHandle CRenderDevice::createProgram(const ProgramDesc& desc) {
    const std::string name = describe(desc.label, "program");
    if (desc.vertexSource.empty() || desc.fragmentSource.empty()) {
        validation_.fail(ValidationError::ProgramSourceMissing, name + " lacks a vertex or fragment source");
        return {};
    }
    for (const auto& b : desc.uniformBlocks)
        if (!b.name.empty() && b.slot >= kMaxUniformSlots) {
            validation_.fail(ValidationError::ProgramSlotRange, name + ": uniform block '" + b.name + "' slot out of range");
            return {};
        }
    for (const auto& b : desc.textures)
        if (!b.name.empty() && b.slot >= kMaxTextureSlots) {
            validation_.fail(ValidationError::ProgramSlotRange, name + ": texture '" + b.name + "' slot out of range");
            return {};
        }
    std::string log;
    NativeId native = driver_->createProgram(desc, log);
    checkBackend("createProgram");
    if (!native) {
        validation_.fail(ValidationError::ProgramCompile, name + " failed to build:\n" + log);
        return {};
    }
    ProgramHandle h = programs_.add({native, desc.label});
    if (!h) {
        driver_->destroyProgram(native);
        validation_.fail(ValidationError::PoolExhausted, "too many live programs");
    }
    return h;
}

void CRenderDevice::destroyProgram(ProgramHandle h) {
    if (auto* r = lookup(programs_, h, "program")) {
        driver_->destroyProgram(r->native);
        programs_.remove(h);
    }
}

PipelineHandle CRenderDevice::createPipeline(const PipelineDesc& desc) {
    const std::string name = describe(desc.label, "pipeline");
    if (!desc.program.valid()) {
        validation_.fail(ValidationError::PipelineProgramMissing, name + " has no program");
        return {};
    }
    auto* program = lookup(programs_, desc.program, "pipeline's program");
    if (!program) return {};
    std::uint32_t usedLocations = 0;
    for (const auto& a : desc.layout.attributes) {
        if (a.format == VertexFormat::None) continue;
        if (a.format >= VertexFormat::Count || a.buffer >= kMaxVertexBuffers ||
            desc.layout.buffers[a.buffer].stride == 0 || a.location >= 32 ||
            a.offset + vertexFormatSize(a.format) > desc.layout.buffers[a.buffer].stride ||
            (usedLocations & (1u << a.location))) {
            validation_.fail(ValidationError::PipelineLayout,
                             name + ": attribute at location " + std::to_string(a.location) +
                                 " has a bad format, buffer slot, offset or a duplicate location");
            return {};
        }
        usedLocations |= 1u << a.location;
    }
    NativeId native = driver_->createPipeline(desc, program->native);
    checkBackend("createPipeline");
    if (!native) {
        validation_.fail(ValidationError::BackendFailure, name + ": backend failed");
        return {};
    }
    PipelineHandle h = pipelines_.add({native, desc, program->native});
    if (!h) {
        driver_->destroyPipeline(native);
        validation_.fail(ValidationError::PoolExhausted, "too many live pipelines");
    }
    return h;
}

void CRenderDevice::destroyPipeline(PipelineHandle h) {
    if (auto* r = lookup(pipelines_, h, "pipeline")) {
        driver_->destroyPipeline(r->native);
        pipelines_.remove(h);
    }
}

TimerQueryHandle CRenderDevice::createTimerQuery() {
    NativeId native = driver_->createTimerQuery();
    checkBackend("createTimerQuery");
    if (!native) {
        validation_.fail(ValidationError::BackendFailure, "timer query: backend failed");
        return {};
    }
    TimerQueryHandle h = timers_.add({native});
    if (!h) {
        driver_->destroyTimerQuery(native);
        validation_.fail(ValidationError::PoolExhausted, "too many live timer queries");
    }
    return h;
}

void CRenderDevice::destroyTimerQuery(TimerQueryHandle h) {
    if (auto* r = lookup(timers_, h, "timer query")) {
        driver_->destroyTimerQuery(r->native);
        timers_.remove(h);
    }
}

// ---- accounting ----------------------------------------------------------------------

ResourceStats CRenderDevice::stats() const {
    ResourceStats s;
    buffers_.forEach([&](auto, auto& r) { ++s.buffers; s.bufferBytes += r.desc.size; });
    textures_.forEach([&](auto, auto& r) { ++s.textures; s.textureBytes += r.bytes; });
    s.views = rtvs_.live() + dsvs_.live() + srvs_.live();
    s.samplers = samplers_.live();
    s.programs = programs_.live();
    s.pipelines = pipelines_.live();
    s.timerQueries = timers_.live();
    return s;
}

std::vector<LiveTexture> CRenderDevice::liveTextures() const {
    std::vector<LiveTexture> out;
    textures_.forEach([&](auto, auto& r) {
        out.push_back({r.label, r.rec.width, r.rec.height, r.rec.mipLevels, r.rec.format, r.bytes});
    });
    std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.label < b.label; });
    return out;
}

} // namespace rtgi::render
