#pragma once
// The OpenGL core-profile driver behind render::IBackendDriver.
//
// Runs on GL 4.5 and up (GLSL 4.50 shaders; GL 3.3 core calls). It keeps a shadow of the state it last
// set so per-draw calls skip what did not change. In debug mode every call is followed by
// a glGetError check and KHR_debug messages go to the engine log (GLDebug.h); errors
// surface through takeError() as RTGI-V-BACKEND-FAILURE, which render tests treat as
// failures.
//
// Storage buffers are GL shader storage buffers and compute is glDispatchCompute (both core
// in GL 4.3). GL does not order storage writes against later reads by itself, so after a draw
// or dispatch that had a storage buffer bound, the next command that could read what it wrote
// first issues glMemoryBarrier (GL_ALL_BARRIER_BITS: one barrier, whatever reads next).
#include <unordered_map>

#include "gl/GLFramebufferCache.h"
#include "gl/GLApi.h"
#include "gl/context/GLContextProvider.h"
#include "render/IBackendDriver.h"

namespace rtgi::gl {

struct GLDriverOptions {
    bool checkErrors = true;     // glGetError after each call (cheap on Mesa)
    IGLContext* context = nullptr;   // current, outlives the driver: swap chain size and present
};

class GLDriver final : public render::IBackendDriver {
public:
    explicit GLDriver(const GLDriverOptions& options);
    ~GLDriver() override;

    render::DeviceInfo info() const override { return info_; }

    render::NativeId createBuffer(const render::BufferDesc& desc) override;
    void destroyBuffer(render::NativeId buffer) override;
    void updateBuffer(render::NativeId buffer, std::size_t offset, const void* data, std::size_t size) override;
    render::NativeId createTexture(const render::TextureDesc& desc, const render::TextureRecord& rec) override;
    void destroyTexture(render::NativeId texture) override;
    void updateTexture(const render::TextureRecord& texture, std::uint32_t mip, const void* data) override;
    void generateMips(const render::TextureRecord& texture) override;
    render::NativeId createView(render::ViewKind kind, const render::ViewRecord& view) override;
    void destroyView(render::ViewKind kind, const render::ViewRecord& view) override;
    render::NativeId createSampler(const render::SamplerDesc& desc) override;
    void destroySampler(render::NativeId sampler) override;
    render::NativeId createProgram(const render::ProgramDesc& desc, std::string& errorLog) override;
    void destroyProgram(render::NativeId program) override;
    render::NativeId createPipeline(const render::PipelineDesc& desc, render::NativeId program) override;
    void destroyPipeline(render::NativeId pipeline) override;
    render::NativeId createComputePipeline(const render::ComputePipelineDesc& desc, render::NativeId program) override;
    void destroyComputePipeline(render::NativeId pipeline) override;
    render::NativeId createTimerQuery() override;
    void destroyTimerQuery(render::NativeId query) override;

    render::SwapChainRecord swapChain() override;
    void beginFrame() override;
    void present() override;
    void beginRenderPass(const render::RenderPassRecord& pass) override;
    void endRenderPass() override;
    void setViewport(const render::Viewport& viewport) override;
    void draw(const render::DrawState& state, const render::DrawCall& call) override;
    void dispatch(const render::DispatchState& state, const std::uint32_t groups[3]) override;
    void copyTexture(const render::TextureRecord& dst, const render::TextureRecord& src) override;
    bool readPixels(const render::TextureRecord& texture, std::uint32_t mip, const render::Rect& rect,
                    render::ReadFormat format, void* out) override;
    bool readBuffer(render::NativeId buffer, std::size_t offset, std::size_t size, void* out) override;
    bool readSwapChain(void* out) override;
    void blitToSwapChain(const render::TextureRecord& texture) override;
    void beginTimer(render::NativeId query) override;
    void endTimer(render::NativeId query) override;
    std::optional<std::uint64_t> timerResultNs(render::NativeId query, bool wait) override;
    void finish() override;
    std::string takeError() override;

private:
    void applyPipeline(const render::DrawState& s);
    void applyVertexInput(const render::DrawState& s, std::uint32_t firstInstance);
    void useProgram(GLuint program);
    void applyResources(const render::ShaderBindings& b);
    // The barrier owed to storage writes of an earlier draw or dispatch, if any.
    void syncStorageWrites();
    GLuint swapChainFbo();
    void releaseOffscreenSwapChain();
    GLuint singleTextureFbo(const render::TextureRecord& t, std::uint32_t mip);   // caller deletes
    void invalidateShadow();

    render::DeviceInfo info_;
    GLDriverOptions options_;
    GLuint vao_ = 0;
    GLuint defaultSampler_ = 0;
    GLFramebufferCache fbos_;
    render::RenderPassRecord pass_;   // the open pass, for its store actions
    GLuint currentFbo_ = 0;
    struct { GLuint fbo = 0, texture = 0; std::uint32_t width = 0, height = 0; } offscreen_;   // headless swap chain
    render::Viewport viewport_;
    std::string pendingError_;
    bool storageWritesPending_ = false;

    // Shadow of what GL has bound now.
    render::NativeId lastPipeline_ = 0;
    GLuint lastProgram_ = 0;
    std::uint32_t enabledAttributes_ = 0;
    struct VertexBinding { render::NativeId buffer = 0; std::size_t offset = 0; std::uint32_t firstInstance = 0; };
    VertexBinding lastVertex_[render::kMaxVertexBuffers];
    render::NativeId lastVertexPipeline_ = 0;
    render::NativeId lastIndexBuffer_ = 0;
    render::NativeId lastTexture_[render::kMaxTextureSlots] = {};
    render::NativeId lastSampler_[render::kMaxTextureSlots] = {};
    render::BoundBuffer lastUniform_[render::kMaxUniformSlots] = {};
    render::BoundBuffer lastStorage_[render::kMaxStorageSlots] = {};
};

} // namespace rtgi::gl
