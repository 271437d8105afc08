#pragma once
// Pixel and vertex formats, and what they cost.
#include <cstdint>
#include <string_view>

namespace rtgi::render {

// Texture formats. Default (zero) means RGBA8.
enum class Format : std::uint8_t {
    Default = 0,
    RGBA8,
    RGBA16F,
    RGBA32F,
    RG16F,
    RG32F,
    R8,
    R16F,
    R32F,
    Depth24,          // 24-bit unsigned normalised depth
    Depth32F,         // 32-bit float depth: pair with reverse-Z for precision far away
    Depth24Stencil8,
    Count
};

constexpr Format resolve(Format f) { return f == Format::Default ? Format::RGBA8 : f; }
bool isDepthFormat(Format f);
bool isColorFormat(Format f);
// Bytes per texel of the format as the backend stores it (Depth24 counts as 4).
std::uint32_t bytesPerTexel(Format f);
std::string_view toString(Format f);

// What CPU layout readPixels() returns.
enum class ReadFormat : std::uint8_t {
    RGBA8 = 0,   // 4 x uint8 per pixel
    RGBA32F,     // 4 x float per pixel
    R32F,        // 1 x float per pixel (first channel, or depth for depth textures)
};
std::uint32_t bytesPerPixel(ReadFormat f);

// Vertex attribute formats. Integer formats reach the shader as ivec/uvec (MD2 frames
// keep their compressed bytes); "Norm" formats are normalised to [0,1] or [-1,1].
enum class VertexFormat : std::uint8_t {
    None = 0,
    Float1, Float2, Float3, Float4,
    UByte4, UByte4Norm,
    Short2, Short2Norm, Short4, Short4Norm,
    UShort2, UShort2Norm,
    Int1, Int2, Int3, Int4,
    UInt1, UInt2, UInt3, UInt4,
    Count
};
std::uint32_t vertexFormatSize(VertexFormat f);

} // namespace rtgi::render
