#pragma once
// The Vulkan 1.3 driver behind render::IBackendDriver.
//
// What it does with the interface's promises, and why:
//
// - Row order. Images are kept in memory exactly as GL keeps them: row 0 is the bottom (the
//   row drawn at clip-space y = -1, sampled at v = 0), and uploads and readbacks reverse rows
//   at the edge, as the GL driver does (GLRowOrder.h says why that beats rendering upside
//   down). Vulkan's viewport is not flipped, so a vertex lands on the same memory row as on
//   GL, gl_FragCoord counts rows the same way, and the pictures match GL's bit for bit where
//   rasterisation does. The one thing this inverts is the winding Vulkan sees, so a GL
//   counter-clockwise front face is VK_FRONT_FACE_CLOCKWISE here (VulkanPipelines.cpp).
// - Depth range. Pipelines take VK_EXT_depth_clip_control's negative-one-to-one mode, so the
//   GL projection matrices and shaders are used unchanged.
// - Ordering. Every command sees what earlier ones wrote (the interface's D3D11-style rule):
//   a full memory barrier goes before each render pass, dispatch and transfer that follows
//   other work, and inside a pass, after a draw that had a storage buffer bound, the pass is
//   suspended for a barrier and resumed (barriers may not sit inside dynamic rendering).
//   Updates of buffers and textures inside an open pass break it the same way, so a uniform
//   buffer updated between two draws is seen by the second only.
// - Layouts. Every image lives in VK_IMAGE_LAYOUT_GENERAL from its creation on: valid for
//   attachments, sampling and copies alike, so no per-subresource layout tracking exists to
//   get wrong. It costs framebuffer compression on some GPUs; lavapipe has none.
// - Pipelines. The interface's PipelineDesc does not name the formats of the targets it will
//   draw into, which Vulkan bakes into a pipeline. So a pipeline is compiled at its first draw
//   into a given set of attachment formats and kept per set (through one VkPipelineCache).
// - Descriptors. One descriptor-set layout serves every program: the uniform, texture and
//   storage slots at the bindings VulkanShaderCompiler.h shifts them to. A draw or dispatch
//   whose bindings differ from the last one writes a fresh set from the frame's pool; empty
//   slots get a small zero buffer or a 1x1 black texture, so a shader never reads an
//   unwritten descriptor.
// - Instancing. firstInstance is applied by offsetting per-instance vertex buffers, as the GL
//   driver does, and Vulkan is always given first instance 0: gl_InstanceID (Vulkan's
//   gl_InstanceIndex) then starts at 0 as GL's does.
// - Memory: one allocation per resource (VulkanMemory.h says why); uploads go through the
//   frame's staging chunks; frames in flight and deferred destruction are VulkanFrames.h's.
// - The swap chain is headless: an RGBA8 image of the surface's size that reads back as GL's
//   off-screen one does. (A window surface is not implemented yet.)
//
// Known on Mesa 22.3's lavapipe: it specialises a large shader on the values of the uniforms
// that decide its branches and loops, or that it keeps in local memory ("uniform inlining",
// at draw time in its own thread). Such a shader may be compiled again at every draw whose
// constant buffers changed, every copy kept; where the uniform lies in its
// constant-buffer slot 0 the draw reads slot -1 and crashes (validation, synchronization
// validation and spirv-val find nothing). Two shaders are written around it, GL's pictures
// unchanged: composite.frag's light loop masks an unreached light with a select, since a
// `continue` there crashes with two or more lights, and horizon.frag takes the G-buffer's
// size from a texture, since from gbufferSize (stored in an array indexed at run time) it is
// compiled at every frame, 1.4 MiB and several ms each. A new shader that crashes lavapipe
// at its first draw, or makes the Vulkan soak (tests/ao/soak_test.cpp) grow, is worth reading
// for the same; tests/ao/vulkan_ao_test.cpp draws two lights on every technique.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/IBackendDriver.h"
#include "vulkan/VulkanFrames.h"
#include "vulkan/VulkanInstance.h"
#include "vulkan/VulkanMemory.h"
#include "vulkan/VulkanShaderCompiler.h"

namespace rtgi::vulkan {

struct VulkanDriverOptions {
    InstanceOptions instance;
    std::uint32_t width = 640, height = 480;   // the headless swap chain's size
};

class VulkanDriver final : public render::IBackendDriver {
public:
    explicit VulkanDriver(const VulkanDriverOptions& options);   // throws rtgi::Error
    ~VulkanDriver() override;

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

    render::SwapChainRecord swapChain() override { return {options_.width, options_.height}; }
    void beginFrame() override {}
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

    // Device memory the driver holds now (VulkanMemory's count), for soak tests.
    std::size_t deviceMemoryBytes() const { return memory_->bytes(); }

    // The native objects behind NativeIds (VulkanDriver.cpp).
    struct Buffer;
    struct Texture;
    struct View;
    struct Sampler;
    struct Program;
    struct Pipeline;
    struct ComputePipeline;

private:
    // ---- passes and ordering (VulkanPipelines.cpp) ----
    void beginRendering(bool resume);
    void suspendPass();          // ends the rendering instance, the pass stays open
    void resumePass();
    // Before a transfer or dispatch: the pass (if any) suspended and a barrier recorded.
    void beforeOutsideWork();
    void afterOutsideWork();     // a barrier, and the pass resumed if one is open
    void barrier();              // a full barrier, unless nothing was recorded since the last
    VkPipeline graphicsPipeline(Pipeline& p);
    VkDescriptorSet descriptorSet(const render::ShaderBindings& b);
    void applyViewport();

    // ---- transfers (VulkanTransfers.cpp) ----
    void uploadImage(Texture& t, std::uint32_t mip, const void* data, VkCommandBuffer cb);
    void clearNewImage(Texture& t, VkCommandBuffer cb);
    bool readImage(Texture& t, std::uint32_t mip, const render::Rect& rect, render::ReadFormat format, void* out);
    void blitImage(VkCommandBuffer cb, Texture& src, std::uint32_t srcMip, Texture& dst, std::uint32_t dstMip,
                   VkFilter filter);
    Texture& swapChainTexture();

    void fail(const std::string& what);   // the first failure becomes takeError()'s

    VulkanDriverOptions options_;
    std::unique_ptr<VulkanInstance> vk_;
    std::unique_ptr<VulkanMemory> memory_;
    VkDevice device_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout pipelineLayout_ = VK_NULL_HANDLE;
    VkPipelineCache pipelineCache_ = VK_NULL_HANDLE;
    VkQueryPool timestamps_ = VK_NULL_HANDLE;
    std::vector<std::uint32_t> freeTimers_;
    std::vector<std::uint64_t> timerSerials_;   // per timer pair: the submission that last wrote it
    std::unique_ptr<VulkanFrames> frames_;
    VulkanShaderCompiler compiler_;
    render::DeviceInfo info_;
    std::string error_;

    // Samplers are shared between equal descriptions: devices may allow as few as 4000.
    std::map<std::string, std::pair<VkSampler, std::uint32_t>> samplers_;   // key -> (sampler, users)
    render::NativeId defaultSamplerRef_ = 0;   // its Sampler, for destroySampler
    VkSampler defaultSampler_ = VK_NULL_HANDLE;
    Buffer* zeroBuffer_ = nullptr;     // empty uniform and storage slots
    Texture* zeroTexture_ = nullptr;   // empty texture slots
    View* zeroView_ = nullptr;
    Texture* swapChain_ = nullptr;
    View* swapChainView_ = nullptr;

    // The open render pass.
    struct {
        bool open = false, rendering = false;
        render::RenderPassRecord record;
        std::uint32_t colorCount = 0;
        VkFormat colorFormats[render::kMaxRenderTargets] = {};
        VkFormat depthFormat = VK_FORMAT_UNDEFINED;
        std::string formatKey;              // the formats above, the key of pipeline variants
        render::Viewport viewport;
        bool storageWritten = false;        // a draw in it had a storage buffer bound
    } pass_;
    bool workSinceBarrier_ = false;         // outside passes: something was recorded since the last barrier

    // What the last draw or dispatch bound, to skip rebinding.
    VkPipeline boundPipeline_ = VK_NULL_HANDLE;
    struct {
        render::ShaderBindings bindings;
        VkDescriptorSet set = VK_NULL_HANDLE;
        std::uint64_t serial = 0;
    } lastSet_;
};

} // namespace rtgi::vulkan
