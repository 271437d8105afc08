#include "scene/CFBO.h"

#include "core/Error.h"

namespace rtgi {
using namespace render;

CFBO::CFBO(CRenderDevice& device, const FBODesc& desc) : device_(device), desc_(desc) { create(); }

CFBO::~CFBO() { destroy(); }

void CFBO::create() {
    const std::string size = std::to_string(desc_.width) + "x" + std::to_string(desc_.height);
    for (std::size_t i = 0; i < desc_.colour.size(); ++i) {
        Colour c;
        c.texture = device_.createTexture({.width = desc_.width, .height = desc_.height, .format = desc_.colour[i],
                                           .bind = Bind::RenderTarget | Bind::ShaderResource,
                                           .label = desc_.colour.size() == 1 ? desc_.label : desc_.label + ".colour" + std::to_string(i)});
        if (c.texture) c.rtv = device_.createRenderTargetView({.texture = c.texture});
        if (c.texture) c.srv = device_.createShaderResourceView({.texture = c.texture});
        colour_.push_back(c);
        if (!c.rtv || !c.srv) {
            destroy();
            throw Error(desc_.label, "cannot create " + size + " colour target " + std::to_string(i));
        }
    }
    if (desc_.depth) {
        depth_ = device_.createTexture({.width = desc_.width, .height = desc_.height, .format = Format::Depth32F,
                                        .bind = Bind::DepthStencil, .label = desc_.label + ".depth"});
        if (depth_) dsv_ = device_.createDepthStencilView({.texture = depth_});
        if (!dsv_) {
            destroy();
            throw Error(desc_.label, "cannot create a " + size + " depth buffer");
        }
    }
}

void CFBO::destroy() {
    for (const Colour& c : colour_) {
        if (c.srv) device_.destroyShaderResourceView(c.srv);
        if (c.rtv) device_.destroyRenderTargetView(c.rtv);
        if (c.texture) device_.destroyTexture(c.texture);
    }
    colour_.clear();
    if (dsv_) device_.destroyDepthStencilView(dsv_);
    if (depth_) device_.destroyTexture(depth_);
    dsv_ = {};
    depth_ = {};
}

void CFBO::resize(std::uint32_t width, std::uint32_t height) {
    if (width == desc_.width && height == desc_.height) return;
    destroy();
    desc_.width = width;
    desc_.height = height;
    create();
}

RenderPassDesc CFBO::pass(std::optional<ClearColor> clear, float depth) const {
    const LoadAction load = clear ? LoadAction::Clear : LoadAction::Load;
    RenderPassDesc p;
    for (const Colour& c : colour_) p.colors.push_back({.view = c.rtv, .load = load, .clear = clear.value_or(ClearColor{})});
    if (dsv_) p.depth = {.view = dsv_, .load = load, .clearDepth = depth};
    return p;
}

} // namespace rtgi
