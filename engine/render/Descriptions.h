#pragma once
// Plain description structs for everything a device creates. Zero means default in
// every field, so `TextureDesc{.width = 256, .height = 256}` is a complete RGBA8
// shader-readable texture, and designated initialisers name only what differs:
//
//     auto gbufferNormal = device.createTexture({
//         .width = w, .height = h, .format = Format::RGBA16F,
//         .bind = Bind::RenderTarget | Bind::ShaderResource, .label = "gbuffer.normal"});
//     auto rtv = device.createRenderTargetView({.texture = gbufferNormal});
//
// Labels show up in validation messages and in the device's resource report.
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "render/Formats.h"
#include "render/Handles.h"

namespace rtgi::render {

// ---- Buffers -------------------------------------------------------------------------

enum class BufferUsage : std::uint8_t {
    Default = 0,   // written once at creation (static geometry)
    Dynamic,       // updated now and then (per-frame uniforms)
    Stream,        // rewritten every frame (CPU-animated vertices)
    Count
};

namespace Bind {
// Bit flags saying how a resource may be bound. For buffers zero means Vertex; for
// textures zero means ShaderResource.
enum : std::uint32_t {
    Vertex = 1u << 0,
    Index = 1u << 1,
    Uniform = 1u << 2,
    ShaderResource = 1u << 3,
    RenderTarget = 1u << 4,
    DepthStencil = 1u << 5,
    // A storage buffer: read and written by shaders of any stage, arrays of any length
    // (GLSL `layout(std430, binding = N) buffer`, Vulkan STORAGE_BUFFER, D3D11's structured
    // buffer behind an unordered-access view). See CRenderContext::setStorageBuffer.
    Storage = 1u << 6,
};
inline constexpr std::uint32_t kBufferFlags = Vertex | Index | Uniform | Storage;
inline constexpr std::uint32_t kTextureFlags = ShaderResource | RenderTarget | DepthStencil;
} // namespace Bind

struct BufferDesc {
    std::size_t size = 0;              // bytes; must be > 0
    BufferUsage usage = BufferUsage::Default;
    std::uint32_t bind = 0;            // Bind::Vertex | Bind::Index | Bind::Uniform | Bind::Storage
    const void* initialData = nullptr; // `size` bytes, or null for uninitialised
    std::string label;
};

// ---- Textures and views --------------------------------------------------------------

struct TextureDesc {
    std::uint32_t width = 0;           // 1 .. DeviceLimits::maxTextureSize
    std::uint32_t height = 0;
    std::uint32_t mipLevels = 0;       // 0 means 1; kFullMipChain means down to 1x1
    Format format = Format::Default;
    std::uint32_t bind = 0;            // Bind::ShaderResource | RenderTarget | DepthStencil
    const void* initialData = nullptr; // level 0, tightly packed rows, top row first
    std::string label;
};
inline constexpr std::uint32_t kFullMipChain = 0xFFFFFFFFu;

struct RenderTargetViewDesc {
    TextureHandle texture;
    std::uint32_t mipLevel = 0;
};

struct DepthStencilViewDesc {
    TextureHandle texture;
};

struct ShaderResourceViewDesc {
    TextureHandle texture;
    std::uint32_t firstMip = 0;
    std::uint32_t mipCount = 0;        // 0 means all levels from firstMip
};

// ---- Samplers ------------------------------------------------------------------------

enum class Filter : std::uint8_t { Default = 0, Linear = Default, Nearest, Count };
enum class MipFilter : std::uint8_t { Default = 0, None = Default, Nearest, Linear, Count };
enum class AddressMode : std::uint8_t { Default = 0, Repeat = Default, ClampToEdge, MirroredRepeat, ClampToBorder, Count };

struct SamplerDesc {
    Filter minFilter = Filter::Default;
    Filter magFilter = Filter::Default;
    MipFilter mipFilter = MipFilter::Default;
    AddressMode addressU = AddressMode::Default;
    AddressMode addressV = AddressMode::Default;
    std::uint32_t maxAnisotropy = 0;   // 0 or 1: off
    std::array<float, 4> borderColor{};
    std::string label;
};

// ---- Shader programs -----------------------------------------------------------------

// Slots a program's uniform blocks, samplers and storage buffers are bound to, as D3D's
// register(b0)/(t0)/(u0). Every stage sees the same slots: a compute dispatch reads the
// uniform, texture and storage bindings a draw would.
inline constexpr std::size_t kMaxUniformSlots = 8;
inline constexpr std::size_t kMaxTextureSlots = 16;
inline constexpr std::size_t kMaxStorageSlots = 8;

// Shaders name their slots themselves: every uniform block, sampler and storage buffer
// carries an explicit binding (GLSL 4.50 `layout(binding = N)`), and the numbers come from
// the header both the shaders and the C++ that binds them include (shaders/include/slots.glsl).
// A program description is therefore only the stage texts and the names for errors.
//
// A program is either a graphics program (vertex and fragment source) or a compute program
// (compute source alone; its work-group size is the shader's `layout(local_size_x = ...)`):
//
//     auto scan = device.createProgram({.computeSource = text, .computeName = "scan.comp"});
//     auto scanPipeline = device.createComputePipeline({.program = scan});
struct ProgramDesc {
    std::string vertexSource;          // complete source in the backend's language (GLSL 4.50 for gl)
    std::string fragmentSource;
    std::string vertexName;            // file names used in compile errors: "gbuffer.vert"
    std::string fragmentName;
    // Names for `#line N K` source numbers K >= 1 (included files), so an error inside an
    // include names that file. CShaderSource fills these.
    std::vector<std::string> vertexIncludes;
    std::vector<std::string> fragmentIncludes;
    std::string computeSource;         // a compute program: this and nothing of the above
    std::string computeName;
    std::vector<std::string> computeIncludes;
    std::string label;
};

// ---- Pipeline state ------------------------------------------------------------------

enum class Topology : std::uint8_t { Default = 0, Triangles = Default, TriangleStrip, Lines, Points, Count };
enum class CullMode : std::uint8_t { Default = 0, Back = Default, Front, None, Count };
enum class CompareFunc : std::uint8_t { Default = 0, Less = Default, LessEqual, Greater, GreaterEqual, Equal, NotEqual, Always, Never, Count };
enum class BlendFactor : std::uint8_t { Default = 0, One = Default, Zero, SrcAlpha, OneMinusSrcAlpha, DstColor, SrcColor, Count };
enum class Toggle : std::uint8_t { Default = 0, On, Off, Count };

inline constexpr std::size_t kMaxVertexAttributes = 16;   // every GL 4.5 device has 16
inline constexpr std::size_t kMaxVertexBuffers = 4;
inline constexpr std::size_t kMaxRenderTargets = 8;

struct VertexAttribute {
    VertexFormat format = VertexFormat::None;   // None: slot unused
    std::uint32_t location = 0;                 // layout(location = N) in the shader
    std::uint32_t offset = 0;                   // bytes from the vertex's start
    std::uint32_t buffer = 0;                   // vertex-buffer slot
};

struct VertexBufferLayout {
    std::uint32_t stride = 0;          // 0: the buffer slot is unused
    bool perInstance = false;          // advance once per instance, not per vertex
};

struct VertexLayout {
    std::array<VertexAttribute, kMaxVertexAttributes> attributes{};
    std::array<VertexBufferLayout, kMaxVertexBuffers> buffers{};
};

struct RasterState {
    CullMode cull = CullMode::Default;
    bool frontClockwise = false;       // default: counter-clockwise faces are front
    bool wireframe = false;
    float depthBias = 0.0f;
    float slopeScaledDepthBias = 0.0f;
};

struct DepthState {
    Toggle test = Toggle::Default;     // Default: on
    Toggle write = Toggle::Default;    // Default: on
    CompareFunc compare = CompareFunc::Default;
};

struct BlendState {
    bool enabled = false;
    BlendFactor src = BlendFactor::Default;
    BlendFactor dst = BlendFactor::Default;
};

struct PipelineDesc {
    ProgramHandle program;
    VertexLayout layout;               // all-empty: the vertex shader makes its own vertices
    Topology topology = Topology::Default;
    RasterState raster;
    DepthState depth;
    BlendState blend;
    std::string label;
};

// A compute pipeline is a compute program and nothing else: compute has no fixed-function
// state. (Vulkan's VkPipeline of the compute kind, D3D11's bound compute shader.)
struct ComputePipelineDesc {
    ProgramHandle program;             // made from a computeSource
    std::string label;
};

// ---- Drawing -------------------------------------------------------------------------

enum class IndexType : std::uint8_t { Default = 0, UInt32 = Default, UInt16 };

struct Viewport {
    std::int32_t x = 0, y = 0;
    std::uint32_t width = 0, height = 0;   // 0: the bound target's size
    float minDepth = 0.0f, maxDepth = 1.0f;
};

struct Rect {
    std::uint32_t x = 0, y = 0, width = 0, height = 0;   // width/height 0: whole texture
};

struct ClearColor {
    float r = 0, g = 0, b = 0, a = 0;
};

// ---- Render passes -------------------------------------------------------------------
//
// Every draw happens inside a render pass, which names the targets it draws into and
// says per attachment what happens to the old contents when the pass begins (load) and
// to the new ones when it ends (store), as Vulkan's, Metal's and D3D12's passes do:
//
//     ctx.beginRenderPass({.colors = {{.view = albedoRtv, .load = LoadAction::Clear, .clear = {0, 0, 0, 1}}},
//                          .depth = {.view = depthDsv, .load = LoadAction::Clear, .clearDepth = 1.0f}});
//     ... draws ...
//     ctx.endRenderPass();
//
// A pass onto the swap chain's back buffer names the swap chain instead of a view:
// `.colors = {{.swapChain = device.swapChain(), .load = LoadAction::Clear}}`.

enum class LoadAction : std::uint8_t {
    Default = 0,
    Load = Default,    // keep what the attachment holds
    Clear,             // fill with the attachment's clear value
    DontCare,          // contents undefined: the pass overwrites every pixel it needs
};

enum class StoreAction : std::uint8_t {
    Default = 0,
    Store = Default,   // keep what the pass drew
    DontCare,          // contents undefined after the pass (a depth buffer no later pass reads)
};

struct ColorAttachment {
    RenderTargetViewHandle view;       // this, or:
    SwapChainHandle swapChain;         // the swap chain's back buffer (the pass's only attachment)
    LoadAction load = LoadAction::Default;
    StoreAction store = StoreAction::Default;
    ClearColor clear;                  // used by LoadAction::Clear
};

struct DepthAttachment {
    DepthStencilViewHandle view;       // null: the pass has no depth buffer
    LoadAction load = LoadAction::Default;
    StoreAction store = StoreAction::Default;
    float clearDepth = 1.0f;           // used by LoadAction::Clear, clamped to [0, 1]
    std::uint8_t clearStencil = 0;
};

struct RenderPassDesc {
    std::vector<ColorAttachment> colors;   // up to kMaxRenderTargets, all the same size
    DepthAttachment depth;
};

} // namespace rtgi::render
