#include "render/CRenderContext.h"

#include <algorithm>

#include "render/DeviceCore.h"
#include "render/ValidateDesc.h"

namespace rtgi::render {

CRenderContext::CRenderContext(detail::CDeviceCore& core) : core_(core) {}

void CRenderContext::afterBackendCall(const char* operation) { core_.checkBackend(operation); }

// ---- frames and passes ---------------------------------------------------------------

bool CRenderContext::swapChainInFrame(SwapChainHandle swapChain, const char* operation) {
    if (!(swapChain == core_.swapChain()))
        return core_.validation().fail(swapChain ? ValidationError::HandleStale : ValidationError::HandleNull,
                                        std::string(operation) + ": not this device's swap chain");
    if (!inFrame_)
        return core_.validation().fail(ValidationError::FrameState,
                                        std::string(operation) + " outside beginFrame/present");
    return true;
}

bool CRenderContext::outsidePass(const char* operation) {
    if (!inPass_) return true;
    return core_.validation().fail(ValidationError::TransferInPass, std::string(operation) + " inside a render pass");
}

void CRenderContext::beginFrame(SwapChainHandle swapChain) {
    if (!(swapChain == core_.swapChain())) {
        swapChainInFrame(swapChain, "beginFrame");
        return;
    }
    if (inFrame_) {
        core_.validation().fail(ValidationError::FrameState, "beginFrame while a frame is open (present it first)");
        return;
    }
    inFrame_ = true;
    core_.driver().beginFrame();
    afterBackendCall("beginFrame");
}

void CRenderContext::present(SwapChainHandle swapChain) {
    if (!swapChainInFrame(swapChain, "present") || !outsidePass("present")) return;
    inFrame_ = false;
    core_.driver().present();
    afterBackendCall("present");
}

bool CRenderContext::resolvePass(const RenderPassDesc& pass, RenderPassRecord& out) {
    auto& v = core_.validation();
    out = RenderPassRecord{};
    colors_.clear();
    depth_ = {};
    const bool swapChain = std::any_of(pass.colors.begin(), pass.colors.end(), [](auto& c) { return c.swapChain.valid(); });
    if (swapChain) {
        if (pass.colors.size() != 1 || pass.colors[0].view.valid() || pass.depth.view.valid())
            return v.fail(ValidationError::PassSwapChainMixed,
                          "a pass onto the swap chain has the back buffer as its only attachment");
        if (!swapChainInFrame(pass.colors[0].swapChain, "render pass onto the swap chain")) return false;
        const SwapChainRecord size = core_.driver().swapChain();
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
        core_.validation().fail(ValidationError::PassNesting, "beginRenderPass inside a render pass (end it first)");
        return;
    }
    RenderPassRecord record;
    if (!resolvePass(pass, record)) return;
    inPass_ = true;
    passOnSwapChain_ = record.swapChain;
    targets_ = record.targets;
    core_.driver().beginRenderPass(record);
    afterBackendCall("beginRenderPass");
}

void CRenderContext::endRenderPass() {
    if (!inPass_) {
        core_.validation().fail(ValidationError::PassNesting, "endRenderPass without a render pass");
        return;
    }
    inPass_ = false;
    passOnSwapChain_ = false;
    core_.driver().endRenderPass();
    afterBackendCall("endRenderPass");
}

bool CRenderContext::resolveTargets(TargetSet& out) {
    auto& v = core_.validation();
    out = TargetSet{};
    if (colors_.size() > kMaxRenderTargets || colors_.size() > core_.info().limits.maxRenderTargets)
        return v.fail(ValidationError::TargetTooMany, std::to_string(colors_.size()) + " colour targets bound");
    if (colors_.empty() && !depth_.valid())
        return v.fail(ValidationError::DrawNoTarget, "no render target and no depth target bound");
    for (std::size_t i = 0; i < colors_.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j)
            if (colors_[i] == colors_[j])
                return v.fail(ValidationError::TargetSameTwice, "a render-target view is bound twice");
        auto* r = core_.resolve(colors_[i], "render-target view");
        if (!r) return false;
        out.colors[out.colorCount++] = r->rec;
    }
    if (depth_.valid()) {
        auto* r = core_.resolve(depth_, "depth-stencil view");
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
        core_.validation().fail(ValidationError::PassRequired, "setViewport outside a render pass");
        return;
    }
    if (!validateViewport(viewport, core_.validation())) return;
    Viewport v = viewport;
    if (v.width == 0) v.width = targets_.width;
    if (v.height == 0) v.height = targets_.height;
    core_.driver().setViewport(v);
}

// ---- bindings ------------------------------------------------------------------------

void CRenderContext::setPipeline(PipelineHandle pipeline) { pipeline_ = pipeline; }

void CRenderContext::setVertexBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset) {
    if (slot >= kMaxVertexBuffers) {
        core_.validation().fail(ValidationError::SlotRange, "vertex-buffer slot " + std::to_string(slot));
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
        core_.validation().fail(ValidationError::SlotRange, "uniform slot " + std::to_string(slot));
        return;
    }
    uniformBuffers_[slot] = {buffer, offset, size};
}

void CRenderContext::setShaderResource(std::uint32_t slot, ShaderResourceViewHandle view, SamplerHandle sampler) {
    if (slot >= kMaxTextureSlots) {
        core_.validation().fail(ValidationError::SlotRange, "texture slot " + std::to_string(slot));
        return;
    }
    textures_[slot] = {view, sampler};
}

void CRenderContext::setStorageBuffer(std::uint32_t slot, BufferHandle buffer, std::size_t offset, std::size_t size) {
    if (slot >= kMaxStorageSlots) {
        core_.validation().fail(ValidationError::SlotRange, "storage slot " + std::to_string(slot));
        return;
    }
    storageBuffers_[slot] = {buffer, offset, size};
}

void CRenderContext::setComputePipeline(ComputePipelineHandle pipeline) { computePipeline_ = pipeline; }

void CRenderContext::updateBuffer(BufferHandle buffer, const void* data, std::size_t size, std::size_t offset) {
    auto* r = core_.resolve(buffer, "buffer");
    if (!r) return;
    if (offset > r->desc.size || size > r->desc.size - offset) {
        core_.validation().fail(ValidationError::BufferRange, "update of " + std::to_string(size) + " bytes at " +
                                                                   std::to_string(offset) + " past the end of a " +
                                                                   std::to_string(r->desc.size) + "-byte buffer");
        return;
    }
    if (size == 0) return;
    core_.driver().updateBuffer(r->native, offset, data, size);
    afterBackendCall("updateBuffer");
}

void CRenderContext::updateTexture(TextureHandle texture, const void* data, std::uint32_t mip) {
    auto* r = core_.resolve(texture, "texture");
    if (!r) return;
    if (mip >= r->rec.mipLevels) {
        core_.validation().fail(ValidationError::TextureUpdateMip, "update of mip " + std::to_string(mip));
        return;
    }
    core_.driver().updateTexture(r->rec, mip, data);
    afterBackendCall("updateTexture");
}

void CRenderContext::generateMips(TextureHandle texture) {
    if (!outsidePass("generateMips")) return;
    auto* r = core_.resolve(texture, "texture");
    if (!r) return;
    core_.driver().generateMips(r->rec);
    afterBackendCall("generateMips");
}

// ---- drawing -------------------------------------------------------------------------

namespace {
// The bytes a binding covers: `size`, or 0 meaning from offset to the end. Null when the
// range leaves the buffer.
std::optional<std::size_t> bindingSize(std::size_t bufferSize, std::size_t offset, std::size_t size) {
    if (offset > bufferSize) return std::nullopt;
    const std::size_t rest = bufferSize - offset;
    if (size == 0) return rest;
    if (size > rest) return std::nullopt;
    return size;
}
} // namespace

bool CRenderContext::resolveBindings(ShaderBindings& out, const TargetSet* targets) {
    auto& v = core_.validation();
    for (std::uint32_t u = 0; u < kMaxUniformSlots; ++u) {
        if (!uniformBuffers_[u].buffer.valid()) continue;
        auto* ub = core_.resolve(uniformBuffers_[u].buffer, "uniform buffer");
        if (!ub) return false;
        if (!(ub->desc.bind & Bind::Uniform)) return v.fail(ValidationError::BufferBindMissing, "uniform buffer lacks Bind::Uniform");
        const auto size = bindingSize(ub->desc.size, uniformBuffers_[u].offset, uniformBuffers_[u].size);
        if (!size) return v.fail(ValidationError::BufferRange, "uniform range past the buffer's end");
        out.uniformBuffers[u] = {ub->native, uniformBuffers_[u].offset, *size};
    }
    const DeviceLimits& limits = core_.info().limits;
    for (std::uint32_t b = 0; b < kMaxStorageSlots; ++b) {
        const UB& bound = storageBuffers_[b];
        if (!bound.buffer.valid()) continue;
        auto* sb = core_.resolve(bound.buffer, "storage buffer");
        if (!sb) return false;
        const std::string slot = "storage slot " + std::to_string(b);
        if (!(sb->desc.bind & Bind::Storage)) return v.fail(ValidationError::BufferBindMissing, slot + ": buffer lacks Bind::Storage");
        const auto size = bindingSize(sb->desc.size, bound.offset, bound.size);
        if (!size || *size == 0) return v.fail(ValidationError::BufferRange, slot + ": empty or past the buffer's end");
        if (bound.offset % limits.storageBufferOffsetAlignment != 0)
            return v.fail(ValidationError::StorageAlignment, slot + ": offset " + std::to_string(bound.offset) +
                                                                 " is not a multiple of " +
                                                                 std::to_string(limits.storageBufferOffsetAlignment));
        if (*size > limits.maxStorageBufferRange)
            return v.fail(ValidationError::StorageRangeTooLarge, slot + ": " + std::to_string(*size) +
                                                                     " bytes; the device binds at most " +
                                                                     std::to_string(limits.maxStorageBufferRange));
        out.storageBuffers[b] = {sb->native, bound.offset, *size};
    }
    for (std::uint32_t t = 0; t < kMaxTextureSlots; ++t) {
        if (!textures_[t].view.valid()) continue;
        auto* srv = core_.resolve(textures_[t].view, "shader-resource view");
        if (!srv) return false;
        for (std::uint32_t c = 0; targets && c < targets->colorCount; ++c)
            if (targets->colors[c].texture.native == srv->rec.texture.native)
                return v.fail(ValidationError::DrawFeedbackLoop, "a texture is both sampled and rendered to");
        out.textures[t].view = srv->rec.native;
        out.textures[t].texture = srv->rec.texture;
        if (textures_[t].sampler.valid()) {
            auto* smp = core_.resolve(textures_[t].sampler, "sampler");
            if (!smp) return false;
            out.textures[t].sampler = smp->native;
        }
    }
    return true;
}

bool CRenderContext::buildDrawState(DrawState& s, bool indexed, std::uint32_t count, std::uint32_t first,
                                    std::int32_t baseVertex, std::uint32_t instanceCount,
                                    std::uint32_t firstInstance) {
    auto& v = core_.validation();
    if (!inPass_) return v.fail(ValidationError::PassRequired, "draw outside a render pass");
    if (!pipeline_.valid()) return v.fail(ValidationError::DrawNoPipeline, "draw without a pipeline");
    auto* p = core_.resolve(pipeline_, "pipeline");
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
        auto* ib = core_.resolve(indexBuffer_, "index buffer");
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
        auto* vb = core_.resolve(vertexBuffers_[b].buffer, "vertex buffer");
        if (!vb) return false;
        if (!(vb->desc.bind & Bind::Vertex)) return v.fail(ValidationError::BufferBindMissing, "vertex buffer lacks Bind::Vertex");
        const std::uint64_t elements = layout.buffers[b].perInstance ? instances : vertices;
        if (elements && vertexBuffers_[b].offset + elements * layout.buffers[b].stride > vb->desc.size)
            return v.fail(ValidationError::DrawRange, "draw reads past the end of vertex-buffer slot " + std::to_string(b));
        s.vertexBuffers[b] = {vb->native, vertexBuffers_[b].offset, vb->desc.size};
    }
    if (!resolveBindings(s.bindings, &current)) return false;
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
    core_.driver().draw(s, {false, vertexCount, firstVertex, 0, instanceCount, firstInstance});
    afterBackendCall("draw");
}

void CRenderContext::drawIndexed(std::uint32_t indexCount, std::uint32_t firstIndex, std::int32_t baseVertex,
                                 std::uint32_t instanceCount, std::uint32_t firstInstance) {
    DrawState s;
    if (!buildDrawState(s, true, indexCount, firstIndex, baseVertex, instanceCount, firstInstance)) return;
    core_.driver().draw(s, {true, indexCount, firstIndex, baseVertex, instanceCount, firstInstance});
    afterBackendCall("drawIndexed");
}

// ---- compute -------------------------------------------------------------------------

void CRenderContext::dispatch(std::uint32_t groupsX, std::uint32_t groupsY, std::uint32_t groupsZ) {
    auto& v = core_.validation();
    if (inPass_) {
        v.fail(ValidationError::DispatchInPass, "dispatch inside a render pass (end it first)");
        return;
    }
    if (!computePipeline_.valid()) {
        v.fail(ValidationError::DispatchNoPipeline, "dispatch without a compute pipeline");
        return;
    }
    auto* p = core_.resolve(computePipeline_, "compute pipeline");
    if (!p) return;
    const std::uint32_t groups[3] = {groupsX, groupsY, groupsZ};
    for (int i = 0; i < 3; ++i)
        if (groups[i] > core_.info().limits.maxComputeWorkGroups[i]) {
            v.fail(ValidationError::DispatchTooLarge, std::to_string(groups[i]) + " work groups in dimension " +
                                                          std::to_string(i) + "; the device allows " +
                                                          std::to_string(core_.info().limits.maxComputeWorkGroups[i]));
            return;
        }
    DispatchState s;
    s.pipeline = p->native;
    s.program = p->program;
    if (!resolveBindings(s.bindings, nullptr)) return;
    if (groupsX == 0 || groupsY == 0 || groupsZ == 0) {
        v.fail(ValidationError::DispatchZeroCount, "dispatch of zero work groups");
        return;
    }
    core_.driver().dispatch(s, groups);
    afterBackendCall("dispatch");
}

// ---- copies and readback -------------------------------------------------------------

void CRenderContext::copyTexture(TextureHandle dst, TextureHandle src) {
    if (!outsidePass("copyTexture")) return;
    auto* d = core_.resolve(dst, "copy destination");
    auto* s = core_.resolve(src, "copy source");
    if (!d || !s) return;
    if (d->rec.width != s->rec.width || d->rec.height != s->rec.height || d->rec.format != s->rec.format) {
        core_.validation().fail(ValidationError::CopyMismatch, "copy between textures of different size or format");
        return;
    }
    if (d == s) {
        core_.validation().fail(ValidationError::CopySameTexture, "copy of a texture onto itself");
        return;
    }
    core_.driver().copyTexture(d->rec, s->rec);
    afterBackendCall("copyTexture");
}

bool CRenderContext::readPixels(TextureHandle texture, std::vector<std::byte>& out, ReadFormat format,
                                const Rect& rectIn, std::uint32_t mip) {
    auto& v = core_.validation();
    if (!outsidePass("readPixels")) return false;
    auto* t = core_.resolve(texture, "readback texture");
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
    bool ok = core_.driver().readPixels(t->rec, mip, rect, format, out.data());
    afterBackendCall("readPixels");
    if (!ok) return v.fail(ValidationError::BackendFailure, "backend readback failed");
    return true;
}

bool CRenderContext::readBuffer(BufferHandle buffer, std::vector<std::byte>& out, std::size_t offset, std::size_t size) {
    if (!outsidePass("readBuffer")) return false;
    auto* b = core_.resolve(buffer, "readback buffer");
    if (!b) return false;
    const auto bytes = bindingSize(b->desc.size, offset, size);
    if (!bytes || *bytes == 0)
        return core_.validation().fail(ValidationError::BufferRange,
                                       "readback of " + std::to_string(size) + " bytes at " + std::to_string(offset) +
                                           " outside a " + std::to_string(b->desc.size) + "-byte buffer");
    out.resize(*bytes);
    bool ok = core_.driver().readBuffer(b->native, offset, *bytes, out.data());
    afterBackendCall("readBuffer");
    if (!ok) return core_.validation().fail(ValidationError::BackendFailure, "backend buffer readback failed");
    return true;
}

bool CRenderContext::readSwapChain(SwapChainHandle swapChain, std::vector<std::byte>& out) {
    if (!swapChainInFrame(swapChain, "readSwapChain") || !outsidePass("readSwapChain")) return false;
    const SwapChainRecord size = core_.driver().swapChain();
    if (size.width == 0 || size.height == 0)
        return core_.validation().fail(ValidationError::ReadbackRange, "readback of an empty swap chain");
    out.resize(std::size_t(size.width) * size.height * 4);
    bool ok = core_.driver().readSwapChain(out.data());
    afterBackendCall("readSwapChain");
    if (!ok) return core_.validation().fail(ValidationError::BackendFailure, "backend swap-chain readback failed");
    return true;
}

void CRenderContext::blitToSwapChain(SwapChainHandle swapChain, TextureHandle texture) {
    if (!swapChainInFrame(swapChain, "blitToSwapChain") || !outsidePass("blitToSwapChain")) return;
    auto* t = core_.resolve(texture, "texture blitted to the swap chain");
    if (!t) return;
    if (!isColorFormat(t->rec.format)) {
        core_.validation().fail(ValidationError::PresentFormat, "only colour textures can be shown in the swap chain");
        return;
    }
    core_.driver().blitToSwapChain(t->rec);
    afterBackendCall("blitToSwapChain");
}

// ---- timing --------------------------------------------------------------------------

void CRenderContext::beginTimer(TimerQueryHandle query) {
    auto* r = core_.resolve(query, "timer query");
    if (!r) return;
    if (runningTimer_.valid()) {
        core_.validation().fail(ValidationError::TimerNested, "timer queries cannot nest");
        return;
    }
    runningTimer_ = query;
    r->state = detail::TimerRec::Running;
    core_.driver().beginTimer(r->native);
}

void CRenderContext::endTimer(TimerQueryHandle query) {
    auto* r = core_.resolve(query, "timer query");
    if (!r) return;
    if (!(runningTimer_ == query)) {
        core_.validation().fail(ValidationError::TimerNotRunning, "endTimer on a query that is not running");
        return;
    }
    runningTimer_ = {};
    r->state = detail::TimerRec::Ended;
    core_.driver().endTimer(r->native);
}

std::optional<double> CRenderContext::timerMilliseconds(TimerQueryHandle query, bool wait) {
    auto* r = core_.resolve(query, "timer query");
    if (!r) return std::nullopt;
    if (r->state != detail::TimerRec::Ended) {
        core_.validation().fail(ValidationError::TimerNotEnded, "result of a timer query that has not ended");
        return std::nullopt;
    }
    auto ns = core_.driver().timerResultNs(r->native, wait);
    if (!ns) return std::nullopt;
    return double(*ns) * 1e-6;
}

void CRenderContext::finish() { core_.driver().finish(); }

} // namespace rtgi::render
