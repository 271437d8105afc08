#pragma once
// An off-screen render target (thesis 4.2.2's CFBO: "frame buffer object, render buffer,
// camera and textures associated with this FBO"), over the backend interface: it owns its
// colour textures, their render-target and shader-resource views, an optional depth
// buffer, and knows the camera that renders into it. A view drawn off screen renders into
// one (CAORenderer::render with its camera, viewport and views); the offscreen renderer's
// frame is one. The backend turns the views into its own framebuffer objects (the GL
// backend's framebuffer cache).
//
//     CFBO fbo(device, {.width = 256, .height = 256, .colour = {Format::RGBA8}, .depth = true});
//     fbo.setCamera(&mirrorCamera);
//     fbo.beginPass(ctx, {0, 0, 0, 1});               // every colour target + depth, cleared
//     ... draw ...
//     ctx.endRenderPass();
//     ctx.setShaderResource(0, fbo.shaderResource(0), sampler);   // another pass reads it
//
// Lives in scene, not render, because it holds the camera (scene/CCamera.h).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/CRenderContext.h"
#include "render/CRenderDevice.h"
#include "scene/CViewport.h"

namespace rtgi {

class CCamera;

struct FBODesc {
    std::uint32_t width = 0, height = 0;
    std::vector<render::Format> colour{render::Format::RGBA8};   // one texture each, in order
    bool depth = false;                                          // a Depth32F buffer as well
    std::string label = "fbo";                                   // textures: label.colour0, label.depth
};

class CFBO {
public:
    // Throws rtgi::Error naming the label when the device refuses a texture or view.
    CFBO(render::CRenderDevice& device, const FBODesc& desc);
    ~CFBO();
    CFBO(const CFBO&) = delete;
    CFBO& operator=(const CFBO&) = delete;

    std::uint32_t width() const { return desc_.width; }
    std::uint32_t height() const { return desc_.height; }
    std::size_t colourCount() const { return colour_.size(); }
    render::TextureHandle colour(std::size_t i) const { return colour_.at(i).texture; }
    render::RenderTargetViewHandle renderTarget(std::size_t i) const { return colour_.at(i).rtv; }
    render::ShaderResourceViewHandle shaderResource(std::size_t i) const { return colour_.at(i).srv; }
    render::TextureHandle depth() const { return depth_; }
    render::DepthStencilViewHandle depthStencil() const { return dsv_; }

    void setCamera(CCamera* camera) { camera_ = camera; }
    CCamera* camera() const { return camera_; }
    // The whole target, seen through its camera.
    CViewport viewport() const { return {0, 0, desc_.width, desc_.height, camera_}; }

    // A render pass onto every colour target and the depth buffer, the viewport the whole
    // size. With a colour it starts by clearing them (colour targets to it, depth to
    // `depth`); without, it keeps what they hold. End it with ctx.endRenderPass().
    render::RenderPassDesc pass(std::optional<render::ClearColor> clear = {}, float depth = 1.0f) const;
    void beginPass(render::CRenderContext& ctx, std::optional<render::ClearColor> clear = {}, float depth = 1.0f) const {
        ctx.beginRenderPass(pass(clear, depth));
    }
    // New textures and views of this size (a no-op at the current size); the old are freed.
    void resize(std::uint32_t width, std::uint32_t height);

private:
    void create();
    void destroy();

    struct Colour {
        render::TextureHandle texture;
        render::RenderTargetViewHandle rtv;
        render::ShaderResourceViewHandle srv;
    };
    render::CRenderDevice& device_;
    FBODesc desc_;
    std::vector<Colour> colour_;
    render::TextureHandle depth_;
    render::DepthStencilViewHandle dsv_;
    CCamera* camera_ = nullptr;
};

} // namespace rtgi
