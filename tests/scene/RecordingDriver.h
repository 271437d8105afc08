#pragma once
// The null backend with a log of the indexed draws it is asked for (what the scene
// manager issues; full-screen passes draw unindexed): which index range, with which
// diffuse texture and object-constants record. A test owns the device it makes, so it
// can read the log that the device's front end cannot show:
//
//     RecordingDriver* log = nullptr;
//     auto device = RecordingDriver::makeDevice(64, 64, log);
//     ... render ...
//     log->draws;   // every indexed draw since
#include <cstdint>
#include <memory>
#include <tuple>
#include <vector>

#include "null/NullDriver.h"
#include "render/CRenderDevice.h"
#include "scene/SceneConstants.h"

namespace rtgi::test {

struct RecordedDraw {
    std::uint32_t firstIndex = 0, indexCount = 0;
    render::NativeId indexBuffer = 0, diffuse = 0;
    std::size_t objectOffset = 0;
    std::uint32_t instances = 1;
    auto key() const { return std::tie(indexBuffer, firstIndex, indexCount, diffuse, objectOffset, instances); }
    bool operator<(const RecordedDraw& o) const { return key() < o.key(); }
    bool operator==(const RecordedDraw& o) const { return key() == o.key(); }
};

class RecordingDriver final : public render::IBackendDriver {
public:
    RecordingDriver(std::uint32_t w, std::uint32_t h) : inner_(w, h) {}
    static std::unique_ptr<render::CRenderDevice> makeDevice(std::uint32_t w, std::uint32_t h, RecordingDriver*& out) {
        auto d = std::make_unique<RecordingDriver>(w, h);
        out = d.get();
        return std::make_unique<render::CRenderDevice>(std::move(d));
    }

    std::vector<RecordedDraw> draws;

    void draw(const render::DrawState& s, const render::DrawCall& c) override {
        if (c.indexed)
            draws.push_back({c.first, c.count, s.indexBuffer.native, s.bindings.textures[Slot::DiffuseMap].view,
                             s.bindings.uniformBuffers[Slot::ObjectBlock].offset, c.instanceCount});
        inner_.draw(s, c);
    }

    // Everything else is the null driver's.
    render::DeviceInfo info() const override { return inner_.info(); }
    render::NativeId createBuffer(const render::BufferDesc& d) override { return inner_.createBuffer(d); }
    void destroyBuffer(render::NativeId b) override { inner_.destroyBuffer(b); }
    void updateBuffer(render::NativeId b, std::size_t o, const void* p, std::size_t n) override { inner_.updateBuffer(b, o, p, n); }
    render::NativeId createTexture(const render::TextureDesc& d, const render::TextureRecord& r) override { return inner_.createTexture(d, r); }
    void destroyTexture(render::NativeId t) override { inner_.destroyTexture(t); }
    void updateTexture(const render::TextureRecord& t, std::uint32_t m, const void* p) override { inner_.updateTexture(t, m, p); }
    void generateMips(const render::TextureRecord& t) override { inner_.generateMips(t); }
    render::NativeId createView(render::ViewKind k, const render::ViewRecord& v) override { return inner_.createView(k, v); }
    void destroyView(render::ViewKind k, const render::ViewRecord& v) override { inner_.destroyView(k, v); }
    render::NativeId createSampler(const render::SamplerDesc& d) override { return inner_.createSampler(d); }
    void destroySampler(render::NativeId s) override { inner_.destroySampler(s); }
    render::NativeId createProgram(const render::ProgramDesc& d, std::string& log) override { return inner_.createProgram(d, log); }
    void destroyProgram(render::NativeId p) override { inner_.destroyProgram(p); }
    render::NativeId createPipeline(const render::PipelineDesc& d, render::NativeId p) override { return inner_.createPipeline(d, p); }
    void destroyPipeline(render::NativeId p) override { inner_.destroyPipeline(p); }
    render::NativeId createComputePipeline(const render::ComputePipelineDesc& d, render::NativeId p) override {
        return inner_.createComputePipeline(d, p);
    }
    void destroyComputePipeline(render::NativeId p) override { inner_.destroyComputePipeline(p); }
    void dispatch(const render::DispatchState& s, const std::uint32_t g[3]) override { inner_.dispatch(s, g); }
    bool readBuffer(render::NativeId b, std::size_t o, std::size_t n, void* out) override { return inner_.readBuffer(b, o, n, out); }
    render::NativeId createTimerQuery() override { return inner_.createTimerQuery(); }
    void destroyTimerQuery(render::NativeId q) override { inner_.destroyTimerQuery(q); }
    render::SwapChainRecord swapChain() override { return inner_.swapChain(); }
    void beginFrame() override { inner_.beginFrame(); }
    void present() override { inner_.present(); }
    void beginRenderPass(const render::RenderPassRecord& p) override { inner_.beginRenderPass(p); }
    void endRenderPass() override { inner_.endRenderPass(); }
    void setViewport(const render::Viewport& v) override { inner_.setViewport(v); }
    void copyTexture(const render::TextureRecord& d, const render::TextureRecord& s) override { inner_.copyTexture(d, s); }
    bool readPixels(const render::TextureRecord& t, std::uint32_t m, const render::Rect& r, render::ReadFormat f, void* out) override {
        return inner_.readPixels(t, m, r, f, out);
    }
    bool readSwapChain(void* out) override { return inner_.readSwapChain(out); }
    void blitToSwapChain(const render::TextureRecord& t) override { inner_.blitToSwapChain(t); }
    void beginTimer(render::NativeId q) override { inner_.beginTimer(q); }
    void endTimer(render::NativeId q) override { inner_.endTimer(q); }
    std::optional<std::uint64_t> timerResultNs(render::NativeId q, bool wait) override { return inner_.timerResultNs(q, wait); }
    void finish() override { inner_.finish(); }
    std::string takeError() override { return inner_.takeError(); }

private:
    null::NullDriver inner_;
};

} // namespace rtgi::test
