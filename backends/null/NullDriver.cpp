#include "null/NullDriver.h"

#include <algorithm>
#include <cstring>

#include "render/BackendRegistry.h"

namespace rtgi::null {
using namespace render;

DeviceInfo NullDriver::info() const {
    DeviceInfo i;
    i.backend = "null";
    i.renderer = "null (draws nothing)";
    i.version = "1";
    i.timerQueries = true;
    return i;
}

NativeId NullDriver::createProgram(const ProgramDesc&, std::string&) {
    ++counters_.programsBuilt;
    return next();
}

void NullDriver::clearColor(const TargetSet&, const ViewRecord& view, const ClearColor& c) {
    ++counters_.clears;
    clearColors_[view.texture.native] = c;
}

void NullDriver::copyTexture(const TextureRecord& dst, const TextureRecord& src) {
    auto it = clearColors_.find(src.native);
    if (it != clearColors_.end()) clearColors_[dst.native] = it->second;
}

bool NullDriver::readPixels(const TextureRecord& t, std::uint32_t, const Rect& r, ReadFormat f, void* out) {
    ++counters_.readbacks;
    ClearColor c{};
    if (auto it = clearColors_.find(t.native); it != clearColors_.end()) c = it->second;
    const std::size_t n = std::size_t(r.width) * r.height;
    if (f == ReadFormat::RGBA8) {
        auto q = [](float v) { return std::uint8_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
        const std::uint8_t px[4] = {q(c.r), q(c.g), q(c.b), q(c.a)};
        for (std::size_t i = 0; i < n; ++i) std::memcpy(static_cast<std::uint8_t*>(out) + 4 * i, px, 4);
    } else if (f == ReadFormat::RGBA32F) {
        const float px[4] = {c.r, c.g, c.b, c.a};
        for (std::size_t i = 0; i < n; ++i) std::memcpy(static_cast<float*>(out) + 4 * i, px, 16);
    } else {
        for (std::size_t i = 0; i < n; ++i) static_cast<float*>(out)[i] = c.r;
    }
    return true;
}

bool NullDriver::readDefault(const Rect& r, void* out) {
    std::memset(out, 0, std::size_t(r.width) * r.height * 4);
    return true;
}

namespace {
class NullSurface final : public IPresentationSurface {
public:
    NullSurface(std::uint32_t w, std::uint32_t h) : w_(w), h_(h) {}
    std::uint32_t width() const override { return w_; }
    std::uint32_t height() const override { return h_; }
    bool windowed() const override { return false; }
    void present() override {}
    std::string name() const override { return "null"; }

private:
    std::uint32_t w_, h_;
};
} // namespace

void registerNullBackend() {
    registerBackend({"null", "validates everything, draws nothing (engine unit tests)", [](const BackendOptions& o) {
                         BackendInstance b;
                         b.surface = std::make_unique<NullSurface>(o.width ? o.width : 640, o.height ? o.height : 480);
                         b.device = std::make_unique<CRenderDevice>(std::make_unique<NullDriver>());
                         return b;
                     }});
}

} // namespace rtgi::null
