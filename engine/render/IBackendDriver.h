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
};

struct DeviceInfo {
    std::string backend;      // "gl", "null"
    std::string renderer;     // "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;      // "4.5 (Core Profile) Mesa 22.3.6"
    DeviceLimits limits;
    bool timerQueries = false;
};

// What the driver knows about a texture: enough to size a readback or an FBO.
struct TextureRecord {
    NativeId native = 0;
    std::uint32_t width = 0, height = 0, mipLevels = 1;
    Format format = Format::RGBA8;
    std::uint32_t bind = 0;
};

enum class ViewKind : std::uint8_t { RenderTarget, DepthStencil, ShaderResource, Count };

struct ViewRecord {
    std::uint32_t handleId = 0;   // stable across GL name reuse: key for FBO caches
    NativeId native = 0;
    TextureRecord texture;
    std::uint32_t firstMip = 0, mipCount = 1;
};

struct TargetSet {
    bool defaultFramebuffer = false;     // the window's back buffer
    std::uint32_t colorCount = 0;
    ViewRecord colors[kMaxRenderTargets];
    bool hasDepth = false;
    ViewRecord depth;
    std::uint32_t width = 0, height = 0; // of the bound targets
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

// The complete state a draw sees. The front hands it to every draw; a driver keeps its
// own shadow copy to skip redundant API calls.
struct DrawState {
    NativeId pipeline = 0;
    const PipelineDesc* pipelineDesc = nullptr;
    NativeId program = 0;
    BoundBuffer vertexBuffers[kMaxVertexBuffers];
    BoundBuffer indexBuffer;
    IndexType indexType = IndexType::UInt32;
    BoundBuffer uniformBuffers[kMaxUniformSlots];
    BoundTexture textures[kMaxTextureSlots];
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

    virtual NativeId createTimerQuery() = 0;
    virtual void destroyTimerQuery(NativeId query) = 0;

    // ---- context ----
    virtual void setTargets(const TargetSet& targets) = 0;
    virtual void setViewport(const Viewport& viewport) = 0;
    virtual void clearColor(const TargetSet& current, const ViewRecord& view, const ClearColor& color) = 0;
    virtual void clearDepthStencil(const TargetSet& current, const ViewRecord& view, float depth, std::uint8_t stencil) = 0;
    virtual void clearDefault(const ClearColor& color, float depth) = 0;
    virtual void draw(const DrawState& state, const DrawCall& call) = 0;
    virtual void copyTexture(const TextureRecord& dst, const TextureRecord& src) = 0;
    virtual bool readPixels(const TextureRecord& texture, std::uint32_t mip, const Rect& rect,
                            ReadFormat format, void* out) = 0;
    virtual bool readDefault(const Rect& rect, void* outRGBA8) = 0;
    // Shows a colour texture in the window's back buffer, scaled to width x height.
    virtual void blitToDefault(const TextureRecord& texture, std::uint32_t width, std::uint32_t height) = 0;
    virtual void beginTimer(NativeId query) = 0;
    virtual void endTimer(NativeId query) = 0;
    virtual std::optional<std::uint64_t> timerResultNs(NativeId query, bool wait) = 0;
    virtual void finish() = 0;

    // First error the API raised since the last call (GL: glGetError), empty if none.
    virtual std::string takeError() = 0;
};

} // namespace rtgi::render
