#include "render/CRenderContext.h"

#include <algorithm>

#include "render/CRenderDevice.h"

namespace rtgi::render {

CRenderContext::CRenderContext(CRenderDevice& device) : device_(device) {}

void CRenderContext::afterBackendCall(const char* operation) { device_.checkBackend(operation); }

// ---- frames and passes ---------------------------------------------------------------

bool CRenderContext::swapChainInFrame(SwapChainHandle swapChain, const char* operation) {
    if (!(swapChain == device_.swapChain()))
        return device_.validation_.fail(swapChain ? ValidationError::HandleStale : ValidationError::HandleNull,
                                        std::string(operation) + ": not this device's swap chain");
    if (!inFrame_)
        return device_.validation_.fail(ValidationError::FrameState,
                                        std::string(operation) + " outside beginFrame/present");
    return true;
}

bool CRenderContext::outsidePass(const char* operation) {
    if (!inPass_) return true;
    return device_.validation_.fail(ValidationError::PassNesting, std::string(operation) + " inside a render pass");
}

void CRenderContext::beginFrame(SwapChainHandle swapChain) {
    if (!(swapChain == device_.swapChain())) {
        swapChainInFrame(swapChain, "beginFrame");
        return;
    }
    if (inFrame_) {
        device_.validation_.fail(ValidationError::FrameState, "beginFrame while a frame is open (present it first)");
        return;
    }
    inFrame_ = true;
    device_.driver_->beginFrame();
    afterBackendCall("beginFrame");
}

void CRenderContext::present(SwapChainHandle swapChain) {
    if (!swapChainInFrame(swapChain, "present") || !outsidePass("present")) return;
    inFrame_ = false;
    device_.driver_->present();
    afterBackendCall("present");
}

bool CRenderContext::resolvePass(const RenderPassDesc& pass, RenderPassRecord& out) {
    auto& v = device_.validation_;
    out = RenderPassRecord{};
    colors_.clear();
    depth_ = {};
    const bool swapChain = std::any_of(pass.colors.begin(), pass.colors.end(), [](auto& c) { return c.swapChain.valid(); });
    if (swapChain) {
        if (pass.colors.size() != 1 || pass.colors[0].view.valid() || pass.depth.view.valid())
            return v.fail(ValidationError::PassSwapChainMixed,
                          "a pass onto the swap chain has the back buffer as its only attachment");
        if (!swapChainInFrame(pass.colors[0].swapChain, "render pass onto the swap chain")) return false;
        const SwapChainRecord size = device_.driver_->swapChain();
        out.swapChain = true;
        out.targets.width = size.width;
        out.targets.height = size.height;
    } else {
        for (const auto& c : pass.colors) colors_.push_back(c.view);
        depth_ = pass.depth.view;
        if (!resolveTargets(out.targets)) return false;
    }
    for (std::size_t i = 0; i < pass.colors.size(); ++i)
        out.colors[i] = {pass.colors[i].load, pass.colors[i].store, pass.colors[i].clear};
    out.depthLoad = pass.depth.load;
    out.depthStore = pass.depth.store;
    out.clearDepth = std::clamp(pass.depth.clearDepth, 0.0f, 1.0f);
    out.clearStencil = pass.depth.clearStencil;
    return true;
}

void CRenderContext::beginRenderPass(const RenderPassDesc& pass) {
    if (inPass_) {
        device_.validation_.fail(ValidationError::PassNesting, "beginRenderPass inside a render pass (end it first)");
        return;
    }
    RenderPassRecord record;
    if (!resolvePass(pass, record)) return;
    inPass_ = true;
    passOnSwapChain_ = record.swapChain;
    targets_ = record.targets;
    device_.driver_->beginRenderPass(record);
    afterBackendCall("beginRenderPass");
}

void CRenderContext::endRenderPass() {
    if (!inPass_) {
        device_.validation_.fail(ValidationError::PassNesting, "endRenderPass without a render pass");
        return;
    }
    inPass_ = false;
    passOnSwapChain_ = false;
    device_.driver_->endRenderPass();
    afterBackendCall("endRenderPass");
}

bool CRenderContext::resolveTargets(TargetSet& out) {
    auto& v = device_.validation_;
    out = TargetSet{};
    if (colors_.size() > kMaxRenderTargets || colors_.size() > device_.info_.limits.maxRenderTargets)
        return v.fail(ValidationError::TargetTooMany, std::to_string(colors_.size()) + " colour targets bound");
    if (colors_.empty() && !depth_.valid())
        return v.fail(ValidationError::DrawNoTarget, "no render target and no depth target bound");
    for (std::size_t i = 0; i < colors_.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j)
            if (colors_[i] == colors_[j])
                return v.fail(ValidationError::TargetSameTwice, "a render-target view is bound twice");
        auto* r = device_.lookup(device_.rtvs_, colors_[i], "render-target view");
        if (!r) return false;
        out.colors[out.colorCount++] = r->rec;
    }
    if (depth_.valid()) {
        auto* r = device_.lookup(device_.dsvs_, depth_, "depth-stencil view");
        if (!r) return false;
        out.hasDepth = true;
        out.depth = r->rec;
    }
    auto mipSize = [](const ViewRecord& r, bool w) {
        return std::max(1u, (w ? r.texture.width : r.texture.height) >> r.firstMip);
    };
    const ViewRecord& first = out.colorCount ? out.colors[0] : out.depth;
    out.width = mipSize(first, true);
    out.height = mipSize(first, false);
    for (std::uint32_t i = 0; i < out.colorCount; ++i)
        if (mipSize(out.colors[i], true) != out.width || mipSize(out.colors[i], false) != out.height)
            return v.fail(ValidationError::TargetSizeMismatch, "bound render targets differ in size");
    if (out.hasDepth && (mipSize(out.depth, true) != out.width || mipSize(out.depth, false) != out.height))
        return v.fail(ValidationError::TargetSizeMismatch, "depth target differs in size from the colour targets");
    return true;
}

void CRenderContext::setViewport(const Viewport& viewport) {
    if (!inPass_) {
        device_.validation_.fail(ValidationError::PassRequired, "setViewport outside a render pass");
        return;
    }
    if (viewport.minDepth < 0 || viewport.maxDepth > 1 || !(viewport.minDepth <= viewport.maxDepth)) {
        device_.validation_.fail(ValidationError::ViewportInvalid, "viewport depth range outside [0,1]");
        return;
    }
    Viewport v = viewport;
    if (v.width == 0) v.width = targets_.width;
    if (v.height == 0) v.height = targets_.height;
    device_.driver_->setViewport(v);
}

// ---- bindings ------------------------------------------------------------------------

void CRenderContext::setPipeline(PipelineHandle pipeline) { pipeline_ = pipeline; }

void CRenderContext::setVertexBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset) {
    if (slot >= kMaxVertexBuffers) {
        device_.validation_.fail(ValidationError::SlotRange, "vertex-buffer slot " + std::to_string(slot));
        return;
    }
    vertexBuffers_[slot] = {buffer, offset};
}

void CRenderContext::setIndexBuffer(BufferHandle buffer, IndexType type, std::size_t offset) {
    indexBuffer_ = buffer;
    indexType_ = type;
    indexOffset_ = offset;
}

void CRenderContext::setUniformBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset, std::size_t size) {
    if (slot >= kMaxUniformSlots) {
        device_.validation_.fail(ValidationError::SlotRange, "uniform slot " + std::to_string(slot));
        return;
    }
    uniformBuffers_[slot] = {buffer, offset, size};
}

void CRenderContext::setShaderResource(std::uint32_t slot, ShaderResourceViewHandle view, SamplerHandle sampler) {
    if (slot >= kMaxTextureSlots) {
        device_.validation_.fail(ValidationError::SlotRange, "texture slot " + std::to_string(slot));
        return;
    }
    textures_[slot] = {view, sampler};
}

void CRenderContext::updateBuffer(BufferHandle buffer, const void* data, std::size_t size, std::size_t offset) {
    auto* r = device_.lookup(device_.buffers_, buffer, "buffer");
    if (!r) return;
    if (offset > r->desc.size || size > r->desc.size - offset) {
        device_.validation_.fail(ValidationError::BufferRange, "update of " + std::to_string(size) + " bytes at " +
                                                                   std::to_string(offset) + " past the end of a " +
                                                                   std::to_string(r->desc.size) + "-byte buffer");
        return;
    }
    if (size == 0) return;
    device_.driver_->updateBuffer(r->native, offset, data, size);
    afterBackendCall("updateBuffer");
}

void CRenderContext::updateTexture(TextureHandle texture, const void* data, std::uint32_t mip) {
    auto* r = device_.lookup(device_.textures_, texture, "texture");
    if (!r) return;
    if (mip >= r->rec.mipLevels) {
        device_.validation_.fail(ValidationError::ViewMipRange, "update of mip " + std::to_string(mip));
        return;
    }
    device_.driver_->updateTexture(r->rec, mip, data);
    afterBackendCall("updateTexture");
}

void CRenderContext::generateMips(TextureHandle texture) {
    if (!outsidePass("generateMips")) return;
    auto* r = device_.lookup(device_.textures_, texture, "texture");
    if (!r) return;
    device_.driver_->generateMips(r->rec);
    afterBackendCall("generateMips");
}

// ---- drawing -------------------------------------------------------------------------

bool CRenderContext::buildDrawState(DrawState& s, bool indexed, std::uint32_t count, std::uint32_t first,
                                    std::int32_t baseVertex, std::uint32_t instanceCount,
                                    std::uint32_t firstInstance) {
    auto& v = device_.validation_;
    if (!inPass_) return v.fail(ValidationError::PassRequired, "draw outside a render pass");
    if (!pipeline_.valid()) return v.fail(ValidationError::DrawNoPipeline, "draw without a pipeline");
    auto* p = device_.lookup(device_.pipelines_, pipeline_, "pipeline");
    if (!p) return false;
    // Targets are re-resolved so a view destroyed since beginRenderPass() is caught here.
    TargetSet current;
    if (!passOnSwapChain_ && !resolveTargets(current)) return false;
    s.pipeline = p->native;
    s.pipelineDesc = &p->desc;
    s.program = p->program;

    // The furthest vertex and instance this draw reads, for range checks per buffer.
    const std::uint64_t instances = std::uint64_t(firstInstance) + instanceCount;
    std::uint64_t vertices = 0;
    if (indexed) {
        if (!indexBuffer_.valid()) return v.fail(ValidationError::DrawIndexBufferMissing, "indexed draw without an index buffer");
        auto* ib = device_.lookup(device_.buffers_, indexBuffer_, "index buffer");
        if (!ib) return false;
        if (!(ib->desc.bind & Bind::Index)) return v.fail(ValidationError::BufferBindMissing, "index buffer lacks Bind::Index");
        const std::uint64_t indexSize = indexType_ == IndexType::UInt16 ? 2 : 4;
        if (indexOffset_ + (std::uint64_t(first) + count) * indexSize > ib->desc.size)
            return v.fail(ValidationError::DrawRange, "draw reads indices past the index buffer's end");
        s.indexBuffer = {ib->native, indexOffset_, ib->desc.size};
        s.indexType = indexType_;
        // Index values are not visible to the CPU; a backend with robust access clamps them.
        (void)baseVertex;
    } else {
        vertices = std::uint64_t(first) + count;
    }
    const auto& layout = p->desc.layout;
    for (std::uint32_t b = 0; b < kMaxVertexBuffers; ++b) {
        if (layout.buffers[b].stride == 0) continue;
        bool used = std::any_of(layout.attributes.begin(), layout.attributes.end(),
                                [&](auto& a) { return a.format != VertexFormat::None && a.buffer == b; });
        if (!used) continue;
        if (!vertexBuffers_[b].buffer.valid())
            return v.fail(ValidationError::DrawVertexBufferMissing, "pipeline reads vertex-buffer slot " +
                                                                        std::to_string(b) + " but none is bound");
        auto* vb = device_.lookup(device_.buffers_, vertexBuffers_[b].buffer, "vertex buffer");
        if (!vb) return false;
        if (!(vb->desc.bind & Bind::Vertex)) return v.fail(ValidationError::BufferBindMissing, "vertex buffer lacks Bind::Vertex");
        const std::uint64_t elements = layout.buffers[b].perInstance ? instances : vertices;
        if (elements && vertexBuffers_[b].offset + elements * layout.buffers[b].stride > vb->desc.size)
            return v.fail(ValidationError::DrawRange, "draw reads past the end of vertex-buffer slot " + std::to_string(b));
        s.vertexBuffers[b] = {vb->native, vertexBuffers_[b].offset, vb->desc.size};
    }
    for (std::uint32_t u = 0; u < kMaxUniformSlots; ++u) {
        if (!uniformBuffers_[u].buffer.valid()) continue;
        auto* ub = device_.lookup(device_.buffers_, uniformBuffers_[u].buffer, "uniform buffer");
        if (!ub) return false;
        if (!(ub->desc.bind & Bind::Uniform)) return v.fail(ValidationError::BufferBindMissing, "uniform buffer lacks Bind::Uniform");
        std::size_t size = uniformBuffers_[u].size ? uniformBuffers_[u].size : ub->desc.size - std::min(ub->desc.size, uniformBuffers_[u].offset);
        if (uniformBuffers_[u].offset + size > ub->desc.size)
            return v.fail(ValidationError::BufferRange, "uniform range past the buffer's end");
        s.uniformBuffers[u] = {ub->native, uniformBuffers_[u].offset, size};
    }
    for (std::uint32_t t = 0; t < kMaxTextureSlots; ++t) {
        if (!textures_[t].view.valid()) continue;
        auto* srv = device_.lookup(device_.srvs_, textures_[t].view, "shader-resource view");
        if (!srv) return false;
        for (std::uint32_t c = 0; c < current.colorCount; ++c)
            if (current.colors[c].texture.native == srv->rec.texture.native)
                return v.fail(ValidationError::TargetSameTwice, "a texture is both sampled and rendered to");
        s.textures[t].view = srv->rec.native;
        s.textures[t].texture = srv->rec.texture;
        if (textures_[t].sampler.valid()) {
            auto* smp = device_.lookup(device_.samplers_, textures_[t].sampler, "sampler");
            if (!smp) return false;
            s.textures[t].sampler = smp->native;
        }
    }
    if (count == 0 || instanceCount == 0) {
        v.fail(ValidationError::DrawZeroCount, "draw of zero vertices or instances");
        return false;
    }
    return true;
}

void CRenderContext::draw(std::uint32_t vertexCount, std::uint32_t firstVertex, std::uint32_t instanceCount,
                          std::uint32_t firstInstance) {
    DrawState s;
    if (!buildDrawState(s, false, vertexCount, firstVertex, 0, instanceCount, firstInstance)) return;
    device_.driver_->draw(s, {false, vertexCount, firstVertex, 0, instanceCount, firstInstance});
    afterBackendCall("draw");
}

void CRenderContext::drawIndexed(std::uint32_t indexCount, std::uint32_t firstIndex, std::int32_t baseVertex,
                                 std::uint32_t instanceCount, std::uint32_t firstInstance) {
    DrawState s;
    if (!buildDrawState(s, true, indexCount, firstIndex, baseVertex, instanceCount, firstInstance)) return;
    device_.driver_->draw(s, {true, indexCount, firstIndex, baseVertex, instanceCount, firstInstance});
    afterBackendCall("drawIndexed");
}

// ---- copies and readback -------------------------------------------------------------

void CRenderContext::copyTexture(TextureHandle dst, TextureHandle src) {
    if (!outsidePass("copyTexture")) return;
    auto* d = device_.lookup(device_.textures_, dst, "copy destination");
    auto* s = device_.lookup(device_.textures_, src, "copy source");
    if (!d || !s) return;
    if (d->rec.width != s->rec.width || d->rec.height != s->rec.height || d->rec.format != s->rec.format) {
        device_.validation_.fail(ValidationError::CopyMismatch, "copy between textures of different size or format");
        return;
    }
    if (d == s) {
        device_.validation_.fail(ValidationError::CopyMismatch, "copy of a texture onto itself");
        return;
    }
    device_.driver_->copyTexture(d->rec, s->rec);
    afterBackendCall("copyTexture");
}

bool CRenderContext::readPixels(TextureHandle texture, std::vector<std::byte>& out, ReadFormat format,
                                const Rect& rectIn, std::uint32_t mip) {
    auto& v = device_.validation_;
    if (!outsidePass("readPixels")) return false;
    auto* t = device_.lookup(device_.textures_, texture, "readback texture");
    if (!t) return false;
    if (mip >= t->rec.mipLevels) return v.fail(ValidationError::ReadbackRange, "readback of mip " + std::to_string(mip));
    const std::uint32_t w = std::max(1u, t->rec.width >> mip), h = std::max(1u, t->rec.height >> mip);
    Rect rect = rectIn;
    if (rect.width == 0) rect.width = w - std::min(rect.x, w);
    if (rect.height == 0) rect.height = h - std::min(rect.y, h);
    if (rect.width == 0 || rect.height == 0 || std::uint64_t(rect.x) + rect.width > w ||
        std::uint64_t(rect.y) + rect.height > h)
        return v.fail(ValidationError::ReadbackRange, "readback rectangle outside the " + std::to_string(w) + "x" +
                                                          std::to_string(h) + " texture");
    if (isDepthFormat(t->rec.format) && format != ReadFormat::R32F)
        return v.fail(ValidationError::ReadbackFormat, "depth textures read back as R32F only");
    out.resize(std::size_t(rect.width) * rect.height * bytesPerPixel(format));
    bool ok = device_.driver_->readPixels(t->rec, mip, rect, format, out.data());
    afterBackendCall("readPixels");
    if (!ok) return v.fail(ValidationError::BackendFailure, "backend readback failed");
    return true;
}

bool CRenderContext::readSwapChain(SwapChainHandle swapChain, std::vector<std::byte>& out) {
    if (!swapChainInFrame(swapChain, "readSwapChain") || !outsidePass("readSwapChain")) return false;
    const SwapChainRecord size = device_.driver_->swapChain();
    if (size.width == 0 || size.height == 0)
        return device_.validation_.fail(ValidationError::ReadbackRange, "readback of an empty swap chain");
    out.resize(std::size_t(size.width) * size.height * 4);
    bool ok = device_.driver_->readSwapChain(out.data());
    afterBackendCall("readSwapChain");
    if (!ok) return device_.validation_.fail(ValidationError::BackendFailure, "backend swap-chain readback failed");
    return true;
}

void CRenderContext::blitToSwapChain(SwapChainHandle swapChain, TextureHandle texture) {
    if (!swapChainInFrame(swapChain, "blitToSwapChain") || !outsidePass("blitToSwapChain")) return;
    auto* t = device_.lookup(device_.textures_, texture, "texture blitted to the swap chain");
    if (!t) return;
    if (!isColorFormat(t->rec.format)) {
        device_.validation_.fail(ValidationError::ReadbackFormat, "only colour textures can be shown in the swap chain");
        return;
    }
    device_.driver_->blitToSwapChain(t->rec);
    afterBackendCall("blitToSwapChain");
}

// ---- timing --------------------------------------------------------------------------

void CRenderContext::beginTimer(TimerQueryHandle query) {
    auto* r = device_.lookup(device_.timers_, query, "timer query");
    if (!r) return;
    if (runningTimer_.valid()) {
        device_.validation_.fail(ValidationError::TimerState, "timer queries cannot nest");
        return;
    }
    runningTimer_ = query;
    r->state = CRenderDevice::TimerRec::Running;
    device_.driver_->beginTimer(r->native);
}

void CRenderContext::endTimer(TimerQueryHandle query) {
    auto* r = device_.lookup(device_.timers_, query, "timer query");
    if (!r) return;
    if (!(runningTimer_ == query)) {
        device_.validation_.fail(ValidationError::TimerState, "endTimer on a query that is not running");
        return;
    }
    runningTimer_ = {};
    r->state = CRenderDevice::TimerRec::Ended;
    device_.driver_->endTimer(r->native);
}

std::optional<double> CRenderContext::timerMilliseconds(TimerQueryHandle query, bool wait) {
    auto* r = device_.lookup(device_.timers_, query, "timer query");
    if (!r) return std::nullopt;
    if (r->state != CRenderDevice::TimerRec::Ended) {
        device_.validation_.fail(ValidationError::TimerState, "result of a timer query that has not ended");
        return std::nullopt;
    }
    auto ns = device_.driver_->timerResultNs(r->native, wait);
    if (!ns) return std::nullopt;
    return double(*ns) * 1e-6;
}

void CRenderContext::finish() { device_.driver_->finish(); }

} // namespace rtgi::render
