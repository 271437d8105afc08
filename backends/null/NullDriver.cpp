#include "null/NullDriver.h"

#include <algorithm>
#include <cstring>

#include "common/HeadlessSurface.h"
#include "core/Error.h"
#include "render/BackendRegistry.h"

namespace rtgi::null {
using namespace render;

DeviceInfo NullDriver::info() const {
    DeviceInfo i;
    i.backend = "null";
    i.renderer = "null (draws nothing)";
    i.version = "1";
    i.timerQueries = true;
    i.limits = limits_;
    return i;
}

NativeId NullDriver::createProgram(const ProgramDesc&, std::string&) {
    ++counters_.programsBuilt;
    return next();
}

namespace {
std::uint8_t unorm8(float v) { return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); }
} // namespace

NullDriver::NullDriver(std::uint32_t swapChainWidth, std::uint32_t swapChainHeight, const DeviceLimits& limits)
    : swapWidth_(swapChainWidth), swapHeight_(swapChainHeight), limits_(limits) {}

NativeId NullDriver::createBuffer(const BufferDesc& desc) {
    const NativeId id = next();
    auto& bytes = buffers_[id];
    bytes.assign(desc.size, 0);
    if (desc.initialData) std::memcpy(bytes.data(), desc.initialData, desc.size);
    return id;
}

// The front has checked the range against the buffer's size.
void NullDriver::updateBuffer(NativeId b, std::size_t offset, const void* data, std::size_t size) {
    std::memcpy(buffers_.at(b).data() + offset, data, size);
}

bool NullDriver::readBuffer(NativeId b, std::size_t offset, std::size_t size, void* out) {
    ++counters_.readbacks;
    std::memcpy(out, buffers_.at(b).data() + offset, size);
    return true;
}

NativeId NullDriver::createTexture(const TextureDesc& desc, const TextureRecord& rec) {
    const NativeId id = next();
    if (desc.initialData) updateTexture({.native = id, .width = rec.width, .height = rec.height, .format = rec.format}, 0,
                                        desc.initialData);
    return id;
}

void NullDriver::updateTexture(const TextureRecord& t, std::uint32_t mip, const void* data) {
    if (mip != 0 || t.format != Format::RGBA8) return;   // only what readbacks of level 0 can show
    Contents& c = contents(t.native);
    c.width = t.width;
    c.height = t.height;
    const auto* p = static_cast<const std::uint8_t*>(data);
    c.pixels.assign(p, p + std::size_t(t.width) * t.height * 4);
}

void NullDriver::beginRenderPass(const RenderPassRecord& pass) {
    const std::uint32_t colors = pass.swapChain ? 1 : pass.targets.colorCount;
    for (std::uint32_t i = 0; i < colors; ++i) {
        if (pass.colors[i].load != LoadAction::Clear) continue;
        ++counters_.clears;
        Contents& c = pass.swapChain ? swapChain_ : contents(pass.targets.colors[i].texture.native);
        c = {pass.colors[i].clear, 0, 0, {}};
    }
    if (pass.targets.hasDepth && pass.depthLoad == LoadAction::Clear) ++counters_.clears;
}

void NullDriver::copyTexture(const TextureRecord& dst, const TextureRecord& src) {
    auto it = contents_.find(src.native);
    contents_[dst.native] = it != contents_.end() ? it->second : Contents{};
}

void NullDriver::read(const Contents& c, const Rect& r, ReadFormat f, void* out) {
    for (std::uint32_t y = 0; y < r.height; ++y)
        for (std::uint32_t x = 0; x < r.width; ++x) {
            const std::size_t i = std::size_t(y) * r.width + x;
            float px[4] = {c.color.r, c.color.g, c.color.b, c.color.a};
            if (!c.pixels.empty())
                for (int k = 0; k < 4; ++k)
                    px[k] = float(c.pixels[(std::size_t(r.y + y) * c.width + r.x + x) * 4 + std::size_t(k)]) / 255.0f;
            if (f == ReadFormat::RGBA8)
                for (int k = 0; k < 4; ++k) static_cast<std::uint8_t*>(out)[4 * i + std::size_t(k)] = unorm8(px[k]);
            else if (f == ReadFormat::RGBA32F) std::memcpy(static_cast<float*>(out) + 4 * i, px, 16);
            else static_cast<float*>(out)[i] = px[0];
        }
}

bool NullDriver::readPixels(const TextureRecord& t, std::uint32_t mip, const Rect& r, ReadFormat f, void* out) {
    ++counters_.readbacks;
    auto it = contents_.find(t.native);
    Contents c = it != contents_.end() ? it->second : Contents{};
    if (mip != 0) c.pixels.clear();   // levels above 0 hold their clear colour only
    read(c, r, f, out);
    return true;
}

bool NullDriver::readSwapChain(void* out) {
    ++counters_.readbacks;
    read(swapChain_, {0, 0, swapWidth_, swapHeight_}, ReadFormat::RGBA8, out);
    return true;
}

// Nearest-neighbour scaling: enough to tell which source row lands where.
void NullDriver::blitToSwapChain(const TextureRecord& t) {
    auto it = contents_.find(t.native);
    const Contents src = it != contents_.end() ? it->second : Contents{};
    swapChain_ = {src.color, 0, 0, {}};
    if (src.pixels.empty()) return;
    swapChain_.width = swapWidth_;
    swapChain_.height = swapHeight_;
    swapChain_.pixels.resize(std::size_t(swapWidth_) * swapHeight_ * 4);
    for (std::uint32_t y = 0; y < swapHeight_; ++y)
        for (std::uint32_t x = 0; x < swapWidth_; ++x) {
            const std::size_t sx = std::size_t(x) * src.width / swapWidth_, sy = std::size_t(y) * src.height / swapHeight_;
            std::memcpy(&swapChain_.pixels[(std::size_t(y) * swapWidth_ + x) * 4], &src.pixels[(sy * src.width + sx) * 4], 4);
        }
}

void registerNullBackend() {
    registerBackend({"null", "validates everything, draws nothing (engine unit tests)", [](const BackendOptions& o) {
                         if (o.specific.has_value())
                             throw Error("null", std::string("the null backend has no options of its own; given ") +
                                                     o.specific.type().name());
                         BackendInstance b;
                         const std::uint32_t w = o.width ? o.width : 640, h = o.height ? o.height : 480;
                         b.surface = std::make_unique<backends::HeadlessSurface>(w, h, "null");
                         b.device = std::make_unique<CRenderDevice>(std::make_unique<NullDriver>(w, h));
                         return b;
                     }});
}

} // namespace rtgi::null
