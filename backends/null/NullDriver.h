#pragma once
// The null backend: accepts everything, draws nothing.
//
// Every call still passes through the validation layer in front of it, so engine code
// (frame graphs, scene managers, AO pass setup) is tested without a GPU. It counts the
// draws it was asked for, and readbacks return the last clear colour of the target so
// simple clear-and-read tests behave like a real device.
#include <cstdint>
#include <unordered_map>

#include "render/IBackendDriver.h"

namespace rtgi::null {

struct NullCounters {
    std::uint64_t draws = 0, clears = 0, readbacks = 0, programsBuilt = 0;
};

class NullDriver final : public render::IBackendDriver {
public:
    render::DeviceInfo info() const override;

    render::NativeId createBuffer(const render::BufferDesc&) override { return next(); }
    void destroyBuffer(render::NativeId) override {}
    void updateBuffer(render::NativeId, std::size_t, const void*, std::size_t) override {}
    render::NativeId createTexture(const render::TextureDesc&, const render::TextureRecord&) override { return next(); }
    void destroyTexture(render::NativeId t) override { clearColors_.erase(t); }
    void updateTexture(const render::TextureRecord&, std::uint32_t, const void*) override {}
    void generateMips(const render::TextureRecord&) override {}
    render::NativeId createView(render::ViewKind, const render::ViewRecord&) override { return next(); }
    void destroyView(render::ViewKind, const render::ViewRecord&) override {}
    render::NativeId createSampler(const render::SamplerDesc&) override { return next(); }
    void destroySampler(render::NativeId) override {}
    render::NativeId createProgram(const render::ProgramDesc&, std::string&) override;
    void destroyProgram(render::NativeId) override {}
    render::NativeId createPipeline(const render::PipelineDesc&, render::NativeId) override { return next(); }
    void destroyPipeline(render::NativeId) override {}
    render::NativeId createTimerQuery() override { return next(); }
    void destroyTimerQuery(render::NativeId) override {}

    void setTargets(const render::TargetSet&) override {}
    void setViewport(const render::Viewport&) override {}
    void clearColor(const render::TargetSet&, const render::ViewRecord& view, const render::ClearColor& c) override;
    void clearDepthStencil(const render::TargetSet&, const render::ViewRecord&, float, std::uint8_t) override { ++counters_.clears; }
    void clearDefault(const render::ClearColor&, float) override { ++counters_.clears; }
    void draw(const render::DrawState&, const render::DrawCall&) override { ++counters_.draws; }
    void copyTexture(const render::TextureRecord& dst, const render::TextureRecord& src) override;
    bool readPixels(const render::TextureRecord& t, std::uint32_t mip, const render::Rect& r, render::ReadFormat f,
                    void* out) override;
    bool readDefault(const render::Rect& r, void* out) override;
    void blitToDefault(const render::TextureRecord&, std::uint32_t, std::uint32_t) override {}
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
    std::unordered_map<render::NativeId, render::ClearColor> clearColors_;
};

// Registers "null" in the backend table.
void registerNullBackend();

} // namespace rtgi::null
