#pragma once
// The null backend: accepts everything, draws nothing.
//
// Every call still passes through the validation layer in front of it, so engine code
// (frame graphs, scene managers, AO pass setup) is tested without a GPU. It counts the
// draws it was asked for and keeps what needs no rasteriser: a texture holds its last
// clear colour, or the RGBA8 pixels uploaded into it, and copies, blits to the swap chain
// and readbacks move those, so clear-, upload- and readback-order tests behave as on a
// real device. A buffer holds the bytes it was made with and updated with, for readBuffer;
// dispatches are counted and run nothing, so what a shader would write never appears.
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "render/IBackendDriver.h"

namespace rtgi::null {

struct NullCounters {
    std::uint64_t draws = 0, dispatches = 0, clears = 0, readbacks = 0, programsBuilt = 0, presents = 0;
};

class NullDriver final : public render::IBackendDriver {
public:
    // `limits`: what info() reports, so tests can reach a device limit without allocating it.
    NullDriver(std::uint32_t swapChainWidth, std::uint32_t swapChainHeight, const render::DeviceLimits& limits = {});
    render::DeviceInfo info() const override;

    render::NativeId createBuffer(const render::BufferDesc& desc) override;
    void destroyBuffer(render::NativeId b) override { buffers_.erase(b); }
    void updateBuffer(render::NativeId b, std::size_t offset, const void* data, std::size_t size) override;
    render::NativeId createTexture(const render::TextureDesc& desc, const render::TextureRecord& rec) override;
    void destroyTexture(render::NativeId t) override { contents_.erase(t); }
    void updateTexture(const render::TextureRecord& t, std::uint32_t mip, const void* data) override;
    void generateMips(const render::TextureRecord&) override {}
    render::NativeId createView(render::ViewKind, const render::ViewRecord&) override { return next(); }
    void destroyView(render::ViewKind, const render::ViewRecord&) override {}
    render::NativeId createSampler(const render::SamplerDesc&) override { return next(); }
    void destroySampler(render::NativeId) override {}
    render::NativeId createProgram(const render::ProgramDesc&, std::string&) override;
    void destroyProgram(render::NativeId) override {}
    render::NativeId createPipeline(const render::PipelineDesc&, render::NativeId) override { return next(); }
    void destroyPipeline(render::NativeId) override {}
    render::NativeId createComputePipeline(const render::ComputePipelineDesc&, render::NativeId) override { return next(); }
    void destroyComputePipeline(render::NativeId) override {}
    render::NativeId createTimerQuery() override { return next(); }
    void destroyTimerQuery(render::NativeId) override {}

    render::SwapChainRecord swapChain() override { return {swapWidth_, swapHeight_}; }
    void beginFrame() override {}
    void present() override { ++counters_.presents; }
    void beginRenderPass(const render::RenderPassRecord& pass) override;
    void endRenderPass() override {}
    void setViewport(const render::Viewport&) override {}
    void draw(const render::DrawState&, const render::DrawCall&) override { ++counters_.draws; }
    void dispatch(const render::DispatchState&, const std::uint32_t[3]) override { ++counters_.dispatches; }
    void copyTexture(const render::TextureRecord& dst, const render::TextureRecord& src) override;
    bool readPixels(const render::TextureRecord& t, std::uint32_t mip, const render::Rect& r, render::ReadFormat f,
                    void* out) override;
    bool readBuffer(render::NativeId b, std::size_t offset, std::size_t size, void* out) override;
    bool readSwapChain(void* out) override;
    void blitToSwapChain(const render::TextureRecord& t) override;
    void beginTimer(render::NativeId) override {}
    void endTimer(render::NativeId) override {}
    std::optional<std::uint64_t> timerResultNs(render::NativeId, bool) override { return 0; }
    void finish() override {}
    std::string takeError() override { return {}; }

    const NullCounters& counters() const { return counters_; }

private:
    render::NativeId next() { return ++lastId_; }
    render::NativeId lastId_ = 0;
    NullCounters counters_;
    // A clear colour everywhere, or (pixels non-empty) width x height RGBA8, top row first.
    struct Contents {
        render::ClearColor color;
        std::uint32_t width = 0, height = 0;
        std::vector<std::uint8_t> pixels;
    };
    Contents& contents(render::NativeId texture) { return contents_[texture]; }
    static void read(const Contents& c, const render::Rect& r, render::ReadFormat f, void* out);
    std::unordered_map<render::NativeId, Contents> contents_;
    std::unordered_map<render::NativeId, std::vector<std::uint8_t>> buffers_;
    Contents swapChain_;
    std::uint32_t swapWidth_, swapHeight_;
    render::DeviceLimits limits_;
};

// Registers "null" in the backend table.
void registerNullBackend();

} // namespace rtgi::null
