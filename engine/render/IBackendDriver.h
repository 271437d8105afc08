#pragma once
// What a backend implements. Only CRenderDevice and CRenderContext call it, and only
// with arguments the validation layer has already checked, so a driver does no
// validation of its own: it translates to its API.
//
// A driver names its objects with a NativeId of its choosing (GL: the object name).
// NativeIds never leave the render layer: users hold typed handles (Handles.h).
// Zero means "creation failed"; the front turns that into an invalid handle and a
// BackendFailure record.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "render/Descriptions.h"

namespace rtgi::render {

using NativeId = std::uint64_t;

struct DeviceLimits {
    std::uint32_t maxTextureSize = 16384;
    std::uint32_t maxRenderTargets = 8;
    // Storage buffers: the largest range one binding may cover, and the multiple its offset
    // must be (GL_MAX_SHADER_STORAGE_BLOCK_SIZE and GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT;
    // Vulkan's maxStorageBufferRange and minStorageBufferOffsetAlignment).
    std::uint64_t maxStorageBufferRange = 128u << 20;
    std::uint32_t storageBufferOffsetAlignment = 256;
    // Work groups one dispatch may launch in x, y and z (GL_MAX_COMPUTE_WORK_GROUP_COUNT,
    // Vulkan's maxComputeWorkGroupCount; 65535 is the least either API guarantees).
    std::uint32_t maxComputeWorkGroups[3] = {65535, 65535, 65535};
};

struct DeviceInfo {
    std::string backend;      // "gl", "null"
    std::string renderer;     // "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;      // "4.5 (Core Profile) Mesa 22.3.6"
    DeviceLimits limits;
    bool timerQueries = false;
};

// What the driver knows about a texture: enough to size a readback or a framebuffer.
struct TextureRecord {
    NativeId native = 0;
    std::uint32_t width = 0, height = 0, mipLevels = 1;
    Format format = Format::RGBA8;
    std::uint32_t bind = 0;
};

enum class ViewKind : std::uint8_t { RenderTarget, DepthStencil, ShaderResource, Count };

struct ViewRecord {
    std::uint32_t handleId = 0;   // stable when the API reuses native names: key for framebuffer caches
    NativeId native = 0;
    TextureRecord texture;
    std::uint32_t firstMip = 0, mipCount = 1;
};

// The views a render pass draws into; also the key of a backend's framebuffer cache.
struct TargetSet {
    std::uint32_t colorCount = 0;
    ViewRecord colors[kMaxRenderTargets];
    bool hasDepth = false;
    ViewRecord depth;
    std::uint32_t width = 0, height = 0; // of the bound targets
};

// What the front hands beginRenderPass: the resolved targets (or the swap chain) and what
// to do with each attachment's contents.
struct RenderPassRecord {
    bool swapChain = false;              // the swap chain's back buffer is the only colour target
    TargetSet targets;                   // views (empty for a swap-chain pass); width/height always set
    struct Color {
        LoadAction load = LoadAction::Load;
        StoreAction store = StoreAction::Store;
        ClearColor clear;
    } colors[kMaxRenderTargets];         // [0] is the swap chain's for a swap-chain pass
    LoadAction depthLoad = LoadAction::Load;
    StoreAction depthStore = StoreAction::Store;
    float clearDepth = 1.0f;
    std::uint8_t clearStencil = 0;
};

// The back buffer's size now (a window's can change between frames).
struct SwapChainRecord {
    std::uint32_t width = 0, height = 0;
};

struct BoundBuffer {
    NativeId native = 0;
    std::size_t offset = 0;
    std::size_t size = 0;
};

struct BoundTexture {
    NativeId view = 0;            // 0: slot empty
    NativeId sampler = 0;         // 0: the backend's default sampler
    TextureRecord texture;
};

// What the shaders of a draw or a dispatch read and write through slots: the same for both
// (a Vulkan backend builds its descriptor set from it, a GL one binds it as it is).
struct ShaderBindings {
    BoundBuffer uniformBuffers[kMaxUniformSlots];    // native 0: slot empty
    BoundTexture textures[kMaxTextureSlots];
    BoundBuffer storageBuffers[kMaxStorageSlots];    // native 0: slot empty
    bool anyStorage() const {
        for (const auto& b : storageBuffers)
            if (b.native) return true;
        return false;
    }
};

// The complete state a draw sees. The front hands it to every draw; a driver keeps its
// own shadow copy to skip redundant API calls.
struct DrawState {
    NativeId pipeline = 0;
    const PipelineDesc* pipelineDesc = nullptr;
    NativeId program = 0;
    BoundBuffer vertexBuffers[kMaxVertexBuffers];
    BoundBuffer indexBuffer;
    IndexType indexType = IndexType::UInt32;
    ShaderBindings bindings;
};

// The complete state a compute dispatch sees.
struct DispatchState {
    NativeId pipeline = 0;
    NativeId program = 0;
    ShaderBindings bindings;
};

struct DrawCall {
    bool indexed = false;
    std::uint32_t count = 0;          // vertices or indices
    std::uint32_t first = 0;          // first vertex or first index
    std::int32_t baseVertex = 0;
    std::uint32_t instanceCount = 1;
    std::uint32_t firstInstance = 0;
};

class IBackendDriver {
public:
    virtual ~IBackendDriver() = default;
    virtual DeviceInfo info() const = 0;

    virtual NativeId createBuffer(const BufferDesc& desc) = 0;
    virtual void destroyBuffer(NativeId buffer) = 0;
    virtual void updateBuffer(NativeId buffer, std::size_t offset, const void* data, std::size_t size) = 0;

    // desc.initialData and updateTexture's data: rows top first (see the transfers below).
    virtual NativeId createTexture(const TextureDesc& desc, const TextureRecord& resolved) = 0;
    virtual void destroyTexture(NativeId texture) = 0;
    virtual void updateTexture(const TextureRecord& texture, std::uint32_t mip, const void* data) = 0;
    virtual void generateMips(const TextureRecord& texture) = 0;

    virtual NativeId createView(ViewKind kind, const ViewRecord& view) = 0;
    virtual void destroyView(ViewKind kind, const ViewRecord& view) = 0;

    virtual NativeId createSampler(const SamplerDesc& desc) = 0;
    virtual void destroySampler(NativeId sampler) = 0;

    // On failure returns 0 and fills errorLog with "file:line: message" lines.
    virtual NativeId createProgram(const ProgramDesc& desc, std::string& errorLog) = 0;
    virtual void destroyProgram(NativeId program) = 0;
    virtual NativeId createPipeline(const PipelineDesc& desc, NativeId program) = 0;
    virtual void destroyPipeline(NativeId pipeline) = 0;
    // `program` was made from a ProgramDesc with a computeSource.
    virtual NativeId createComputePipeline(const ComputePipelineDesc& desc, NativeId program) = 0;
    virtual void destroyComputePipeline(NativeId pipeline) = 0;

    virtual NativeId createTimerQuery() = 0;
    virtual void destroyTimerQuery(NativeId query) = 0;

    // ---- frames and passes ----
    // The swap chain the backend made for its surface: a window's back buffers, or headless
    // an off-screen image of the surface's size, so that every backend can be read back.
    virtual SwapChainRecord swapChain() = 0;
    virtual void beginFrame() = 0;             // acquire the next back buffer
    virtual void present() = 0;                // show it; its contents are undefined afterwards
    virtual void beginRenderPass(const RenderPassRecord& pass) = 0;   // binds, applies load actions,
                                                                        // viewport = whole target
    virtual void endRenderPass() = 0;                                   // applies store actions
    virtual void setViewport(const Viewport& viewport) = 0;            // inside a pass; resolved size
    virtual void draw(const DrawState& state, const DrawCall& call) = 0;

    // ---- compute (outside passes) ----
    // groups[i] work groups in each dimension, each 1..maxComputeWorkGroups[i].
    virtual void dispatch(const DispatchState& state, const std::uint32_t groups[3]) = 0;

    // Ordering: every command sees what the commands before it wrote, storage-buffer writes
    // of draws and dispatches included; the front inserts no barriers. A backend whose API
    // needs them (glMemoryBarrier, vkCmdPipelineBarrier) places them itself, before the
    // first command that could read what a storage write left.

    // ---- transfers (outside passes) ----
    // Image rows at this interface are top row first: row 0 of data and of readbacks is the
    // top of the image (the row drawn at clip-space y = +1, sampled at v = 1). A backend whose
    // API counts rows differently converts.
    virtual void copyTexture(const TextureRecord& dst, const TextureRecord& src) = 0;
    // rect.y counts from the top row.
    virtual bool readPixels(const TextureRecord& texture, std::uint32_t mip, const Rect& rect,
                            ReadFormat format, void* out) = 0;
    // `size` bytes of a buffer from `offset`, as the GPU holds them after every earlier command.
    virtual bool readBuffer(NativeId buffer, std::size_t offset, std::size_t size, void* out) = 0;
    // The current back buffer, RGBA8, whole, top row first.
    virtual bool readSwapChain(void* outRGBA8) = 0;
    // Copies a colour texture into the current back buffer, scaled to its size (linear filter).
    virtual void blitToSwapChain(const TextureRecord& texture) = 0;
    virtual void beginTimer(NativeId query) = 0;
    virtual void endTimer(NativeId query) = 0;
    virtual std::optional<std::uint64_t> timerResultNs(NativeId query, bool wait) = 0;
    virtual void finish() = 0;

    // First error the API raised since the last call (GL: glGetError), empty if none.
    virtual std::string takeError() = 0;
};

} // namespace rtgi::render
