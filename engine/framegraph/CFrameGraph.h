#pragma once
// A frame as a graph of passes: model only what a frame requires.
//
// Passes declare the textures they create, read and write; compile() walks back from the
// graph's outputs, drops every pass whose results nobody reads, and allocates a texture
// only for what survives. Textures whose lifetimes (first to last pass that touches them)
// do not overlap and whose descriptions match share one allocation, so the blur's
// intermediate and the raw AO, say, cost one texture between them when they can.
//
//     CFrameGraph g(device);
//     auto frame = g.importTarget("frame", frameRtv, frameTexture, w, h);
//     FGResource ao;
//     g.addPass("ssao", [&](FGBuilder& b) { b.read(normal); ao = b.create({"ao", w, h, Format::R16F}); },
//               [&](FGContext& c) { ... c.rtv(ao) ... });
//     g.addPass("composite", [&](FGBuilder& b) { b.read(ao); b.write(frame); }, ...);
//     g.compile();            // culls, allocates
//     g.execute(ctx);         // runs the surviving passes in order
//     g.allocations();        // what it holds: tests assert the exact set
//
// The graph is rebuilt when settings change (the AO pipeline does it), not every frame.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"

namespace rtgi {

struct FGResource {
    std::uint32_t index = ~0u;
    bool valid() const { return index != ~0u; }
};

struct FGTextureDesc {
    std::string name;
    std::uint32_t width = 0, height = 0;
    render::Format format = render::Format::RGBA8;
};

class FGBuilder {
public:
    FGResource create(const FGTextureDesc& desc);   // written by this pass
    void read(FGResource r);
    FGResource write(FGResource r);                 // an imported or earlier resource

private:
    friend class CFrameGraph;
    FGBuilder(class CFrameGraph& g, std::uint32_t pass) : graph_(g), pass_(pass) {}
    class CFrameGraph& graph_;
    std::uint32_t pass_;
};

class FGContext {
public:
    render::RenderTargetViewHandle rtv(FGResource r) const;
    render::DepthStencilViewHandle dsv(FGResource r) const;
    render::ShaderResourceViewHandle srv(FGResource r) const;
    render::TextureHandle texture(FGResource r) const;
    std::uint32_t width(FGResource r) const;
    std::uint32_t height(FGResource r) const;
    render::CRenderContext& ctx;

private:
    friend class CFrameGraph;
    FGContext(const class CFrameGraph& g, render::CRenderContext& c) : ctx(c), graph_(g) {}
    const class CFrameGraph& graph_;
};

struct FGAllocation {
    std::string name;          // the resources sharing it, joined by '+'
    std::uint32_t width = 0, height = 0;
    render::Format format = render::Format::RGBA8;
    std::size_t bytes = 0;
};

class CFrameGraph {
public:
    explicit CFrameGraph(render::CRenderDevice& device) : device_(device) {}
    ~CFrameGraph();
    CFrameGraph(const CFrameGraph&) = delete;
    CFrameGraph& operator=(const CFrameGraph&) = delete;

    // A texture made elsewhere (the application's frame); never culled or freed here.
    FGResource importTarget(const std::string& name, render::TextureHandle texture, render::RenderTargetViewHandle rtv,
                            render::DepthStencilViewHandle dsv, std::uint32_t width, std::uint32_t height);
    void addPass(const std::string& name, std::function<void(FGBuilder&)> setup,
                 std::function<void(FGContext&)> execute);
    // Marks what the frame must produce; everything not leading to an output is culled.
    void markOutput(FGResource r);

    void compile();
    void execute(render::CRenderContext& ctx);
    void clear();              // frees every allocation; the graph can be built again

    std::vector<std::string> executedPasses() const;
    std::vector<FGAllocation> allocations() const;
    std::size_t allocatedBytes() const;
    // Whether a resource survived culling (a debug view reads back only what exists).
    bool alive(FGResource r) const;
    // The texture behind a surviving resource (invalid when culled).
    render::TextureHandle texture(FGResource r) const;
    // Its shader-resource view (invalid when culled): a pass run after the frame, on what
    // the frame left (a readback of a buffer the frame did not need), reads it.
    render::ShaderResourceViewHandle srv(FGResource r) const;

private:
    friend class FGBuilder;
    friend class FGContext;
    struct Resource {
        FGTextureDesc desc;
        bool imported = false;
        render::TextureHandle texture;
        render::RenderTargetViewHandle rtv;
        render::DepthStencilViewHandle dsv;
        render::ShaderResourceViewHandle srv;
        std::uint32_t producer = ~0u;
        std::int32_t first = -1, last = -1;   // pass indices that touch it, after culling
        std::int32_t physical = -1;
        bool needed = false;
    };
    struct Pass {
        std::string name;
        std::function<void(FGContext&)> execute;
        std::vector<std::uint32_t> reads, writes;
        bool alive = false;
    };
    struct Physical {
        FGTextureDesc desc;
        std::string names;
        render::TextureHandle texture;
        render::RenderTargetViewHandle rtv;
        render::DepthStencilViewHandle dsv;
        render::ShaderResourceViewHandle srv;
        std::int32_t busyUntil = -1;
        std::size_t bytes = 0;
    };

    render::CRenderDevice& device_;
    std::vector<Resource> resources_;
    std::vector<Pass> passes_;
    std::vector<Physical> physical_;
    std::vector<std::uint32_t> outputs_;
};

} // namespace rtgi
