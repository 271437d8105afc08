#include "framegraph/CFrameGraph.h"

#include <algorithm>

#include "core/Error.h"

namespace rtgi {
using namespace render;

FGResource FGBuilder::create(const FGTextureDesc& desc) {
    CFrameGraph::Resource r;
    r.desc = desc;
    r.producer = pass_;
    graph_.resources_.push_back(std::move(r));
    auto index = std::uint32_t(graph_.resources_.size() - 1);
    graph_.passes_[pass_].writes.push_back(index);
    return {index};
}

void FGBuilder::read(FGResource r) {
    if (!r.valid() || r.index >= graph_.resources_.size()) throw Error("frame graph: pass reads an unknown resource");
    graph_.passes_[pass_].reads.push_back(r.index);
}

FGResource FGBuilder::write(FGResource r) {
    if (!r.valid() || r.index >= graph_.resources_.size()) throw Error("frame graph: pass writes an unknown resource");
    graph_.passes_[pass_].writes.push_back(r.index);
    if (graph_.resources_[r.index].producer == ~0u || graph_.resources_[r.index].imported)
        graph_.resources_[r.index].producer = pass_;
    return r;
}


RenderTargetViewHandle FGContext::rtv(FGResource r) const { return graph_.resources_.at(r.index).rtv; }
DepthStencilViewHandle FGContext::dsv(FGResource r) const { return graph_.resources_.at(r.index).dsv; }
ShaderResourceViewHandle FGContext::srv(FGResource r) const { return graph_.resources_.at(r.index).srv; }
TextureHandle FGContext::texture(FGResource r) const { return graph_.resources_.at(r.index).texture; }
std::uint32_t FGContext::width(FGResource r) const { return graph_.resources_.at(r.index).desc.width; }
std::uint32_t FGContext::height(FGResource r) const { return graph_.resources_.at(r.index).desc.height; }

CFrameGraph::~CFrameGraph() { clear(); }

FGResource CFrameGraph::importTarget(const std::string& name, TextureHandle texture, RenderTargetViewHandle rtv,
                                     DepthStencilViewHandle dsv, std::uint32_t width, std::uint32_t height) {
    Resource r;
    r.desc = {name, width, height, Format::RGBA8};
    r.imported = true;
    r.texture = texture;
    r.rtv = rtv;
    r.dsv = dsv;
    resources_.push_back(std::move(r));
    return {std::uint32_t(resources_.size() - 1)};
}

void CFrameGraph::addPass(const std::string& name, std::function<void(FGBuilder&)> setup,
                          std::function<void(FGContext&)> execute) {
    passes_.push_back({name, std::move(execute), {}, {}, false});
    FGBuilder b(*this, std::uint32_t(passes_.size() - 1));
    setup(b);
}

void CFrameGraph::markOutput(FGResource r) { outputs_.push_back(r.index); }

void CFrameGraph::compile() {
    // Culling: a resource is needed when an output depends on it; a pass lives when it
    // writes something needed. Walk passes backwards so producers see their readers.
    for (auto& r : resources_) r.needed = false;
    for (auto o : outputs_) resources_.at(o).needed = true;
    for (std::size_t i = passes_.size(); i-- > 0;) {
        Pass& p = passes_[i];
        p.alive = std::any_of(p.writes.begin(), p.writes.end(), [&](auto w) { return resources_[w].needed; });
        if (p.alive)
            for (auto rd : p.reads) resources_[rd].needed = true;
    }
    // Lifetimes over the surviving passes.
    for (auto& r : resources_) r.first = r.last = -1;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        if (!passes_[i].alive) continue;
        auto touch = [&](std::uint32_t idx) {
            Resource& r = resources_[idx];
            if (r.first < 0) r.first = std::int32_t(i);
            r.last = std::int32_t(i);
        };
        for (auto w : passes_[i].writes) touch(w);
        for (auto rd : passes_[i].reads) touch(rd);
    }
    for (auto o : outputs_) resources_[o].last = std::int32_t(passes_.size());
    // Allocation in order of first use; an allocation is reused by a later resource of
    // the same description once its last user has run.
    std::vector<std::uint32_t> order;
    for (std::uint32_t i = 0; i < resources_.size(); ++i)
        // Everything a surviving pass touches, needed downstream or not (a depth buffer
        // only its own pass uses still has to exist while that pass runs).
        if (!resources_[i].imported && resources_[i].first >= 0) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return resources_[a].first < resources_[b].first; });
    for (auto idx : order) {
        Resource& r = resources_[idx];
        std::int32_t chosen = -1;
        for (std::size_t p = 0; p < physical_.size(); ++p) {
            const auto& ph = physical_[p];
            if (ph.busyUntil < r.first && ph.desc.width == r.desc.width && ph.desc.height == r.desc.height &&
                ph.desc.format == r.desc.format) {
                chosen = std::int32_t(p);
                break;
            }
        }
        if (chosen < 0) {
            Physical ph;
            ph.desc = r.desc;
            const bool depth = isDepthFormat(r.desc.format);
            ph.texture = device_.createTexture({.width = r.desc.width, .height = r.desc.height, .format = r.desc.format,
                                                .bind = (depth ? Bind::DepthStencil : Bind::RenderTarget) | Bind::ShaderResource,
                                                .label = r.desc.name});
            if (!ph.texture) throw Error("frame graph: cannot allocate '" + r.desc.name + "'");
            if (depth) ph.dsv = device_.createDepthStencilView({.texture = ph.texture});
            else ph.rtv = device_.createRenderTargetView({.texture = ph.texture});
            ph.srv = device_.createShaderResourceView({.texture = ph.texture});
            ph.bytes = std::size_t(r.desc.width) * r.desc.height * bytesPerTexel(r.desc.format);
            physical_.push_back(std::move(ph));
            chosen = std::int32_t(physical_.size() - 1);
        }
        Physical& ph = physical_[std::size_t(chosen)];
        ph.busyUntil = r.last;
        ph.names += (ph.names.empty() ? "" : "+") + r.desc.name;
        r.physical = chosen;
        r.texture = ph.texture;
        r.rtv = ph.rtv;
        r.dsv = ph.dsv;
        r.srv = ph.srv;
    }
}

void CFrameGraph::execute(CRenderContext& ctx) {
    FGContext c(*this, ctx);
    for (auto& p : passes_)
        if (p.alive) p.execute(c);
}

void CFrameGraph::clear() {
    for (auto& ph : physical_) {
        if (ph.rtv) device_.destroyRenderTargetView(ph.rtv);
        if (ph.dsv) device_.destroyDepthStencilView(ph.dsv);
        if (ph.srv) device_.destroyShaderResourceView(ph.srv);
        if (ph.texture) device_.destroyTexture(ph.texture);
    }
    physical_.clear();
    resources_.clear();
    passes_.clear();
    outputs_.clear();
}

std::vector<std::string> CFrameGraph::executedPasses() const {
    std::vector<std::string> names;
    for (auto& p : passes_)
        if (p.alive) names.push_back(p.name);
    return names;
}

std::vector<FGAllocation> CFrameGraph::allocations() const {
    std::vector<FGAllocation> out;
    for (auto& ph : physical_) out.push_back({ph.names, ph.desc.width, ph.desc.height, ph.desc.format, ph.bytes});
    return out;
}

std::size_t CFrameGraph::allocatedBytes() const {
    std::size_t n = 0;
    for (auto& ph : physical_) n += ph.bytes;
    return n;
}

bool CFrameGraph::alive(FGResource r) const {
    return r.valid() && r.index < resources_.size() && (resources_[r.index].imported || resources_[r.index].physical >= 0);
}

} // namespace rtgi

namespace rtgi {
render::TextureHandle CFrameGraph::texture(FGResource r) const {
    return alive(r) ? resources_[r.index].texture : render::TextureHandle{};
}
render::ShaderResourceViewHandle CFrameGraph::srv(FGResource r) const {
    return alive(r) ? resources_[r.index].srv : render::ShaderResourceViewHandle{};
}
} // namespace rtgi
