#pragma once
// Typed, generation-counted handles: the only way a resource crosses the backend
// interface. No GL name or pointer ever does.
//
// A handle is 32 bits: the low 16 are a pool slot (0 is never used, so a zero-initialised
// handle is "none"), the high 16 the slot's generation when the resource was made.
// Destroying a resource bumps its slot's generation, so an old copy of the handle is
// detected as stale (RTGI-V-HANDLE-STALE) instead of silently naming a new resource.
// The tag type keeps a texture handle from being passed where a view is expected.
#include <cstdint>
#include <functional>

namespace rtgi::render {

template <class Tag>
struct Handle {
    std::uint32_t id = 0;

    constexpr bool valid() const { return id != 0; }
    constexpr explicit operator bool() const { return valid(); }
    constexpr std::uint16_t slot() const { return std::uint16_t(id & 0xFFFFu); }
    constexpr std::uint16_t generation() const { return std::uint16_t(id >> 16); }
    static constexpr Handle make(std::uint16_t slot, std::uint16_t generation) {
        return Handle{std::uint32_t(generation) << 16 | slot};
    }
    friend constexpr bool operator==(Handle a, Handle b) { return a.id == b.id; }
};

using BufferHandle = Handle<struct BufferTag>;
using TextureHandle = Handle<struct TextureTag>;
using RenderTargetViewHandle = Handle<struct RenderTargetViewTag>;
using DepthStencilViewHandle = Handle<struct DepthStencilViewTag>;
using ShaderResourceViewHandle = Handle<struct ShaderResourceViewTag>;
using SamplerHandle = Handle<struct SamplerTag>;
using ProgramHandle = Handle<struct ProgramTag>;
using PipelineHandle = Handle<struct PipelineTag>;
using ComputePipelineHandle = Handle<struct ComputePipelineTag>;
using TimerQueryHandle = Handle<struct TimerQueryTag>;
using SwapChainHandle = Handle<struct SwapChainTag>;

} // namespace rtgi::render

template <class Tag>
struct std::hash<rtgi::render::Handle<Tag>> {
    std::size_t operator()(rtgi::render::Handle<Tag> h) const noexcept { return h.id; }
};
