#include "vulkan/VulkanFormats.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <initializer_list>

namespace rtgi::vulkan {
using render::Format;

namespace {

bool supports(VkPhysicalDevice device, VkFormat f, std::uint32_t bind) {
    VkFormatProperties p;
    vkGetPhysicalDeviceFormatProperties(device, f, &p);
    VkFormatFeatureFlags need = VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
    if (bind & render::Bind::ShaderResource) need |= VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT;
    if (bind & render::Bind::RenderTarget) need |= VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT;
    if (bind & render::Bind::DepthStencil) need |= VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT;
    return (p.optimalTilingFeatures & need) == need;
}

VkFormat firstSupported(VkPhysicalDevice device, std::uint32_t bind, std::initializer_list<VkFormat> candidates) {
    for (VkFormat f : candidates)
        if (supports(device, f, bind)) return f;
    return VK_FORMAT_UNDEFINED;
}

float halfToFloat(std::uint16_t h) {
    const std::uint32_t sign = std::uint32_t(h >> 15) << 31, exponent = (h >> 10) & 0x1F, mantissa = h & 0x3FF;
    float magnitude;
    if (exponent == 0) magnitude = std::ldexp(float(mantissa), -24);
    else if (exponent == 31) magnitude = mantissa ? NAN : INFINITY;
    else magnitude = std::ldexp(float(mantissa | 0x400), int(exponent) - 25);
    std::uint32_t bits;
    std::memcpy(&bits, &magnitude, 4);
    bits |= sign;
    float out;
    std::memcpy(&out, &bits, 4);
    return out;
}

// One texel of `vk` as RGBA floats, missing channels 0, 0, 1 as GL reads them.
void decode(VkFormat vk, const std::byte* p, float rgba[4]) {
    rgba[0] = rgba[1] = rgba[2] = 0.0f;
    rgba[3] = 1.0f;
    auto u8 = [&](int i) { return float(std::uint8_t(p[i])) / 255.0f; };
    auto f16 = [&](int i) { std::uint16_t h; std::memcpy(&h, p + 2 * i, 2); return halfToFloat(h); };
    auto f32 = [&](int i) { float f; std::memcpy(&f, p + 4 * i, 4); return f; };
    switch (vk) {
    case VK_FORMAT_R8G8B8A8_UNORM: for (int i = 0; i < 4; ++i) rgba[i] = u8(i); break;
    case VK_FORMAT_R16G16B16A16_SFLOAT: for (int i = 0; i < 4; ++i) rgba[i] = f16(i); break;
    case VK_FORMAT_R32G32B32A32_SFLOAT: for (int i = 0; i < 4; ++i) rgba[i] = f32(i); break;
    case VK_FORMAT_R16G16_SFLOAT: rgba[0] = f16(0); rgba[1] = f16(1); break;
    case VK_FORMAT_R32G32_SFLOAT: rgba[0] = f32(0); rgba[1] = f32(1); break;
    case VK_FORMAT_R8_UNORM: rgba[0] = u8(0); break;
    case VK_FORMAT_R16_SFLOAT: rgba[0] = f16(0); break;
    case VK_FORMAT_R32_SFLOAT: case VK_FORMAT_D32_SFLOAT: case VK_FORMAT_D32_SFLOAT_S8_UINT: rgba[0] = f32(0); break;
    case VK_FORMAT_X8_D24_UNORM_PACK32: case VK_FORMAT_D24_UNORM_S8_UINT: {
        std::uint32_t v;
        std::memcpy(&v, p, 4);
        rgba[0] = float(v & 0xFFFFFFu) / float(0xFFFFFFu);
        break;
    }
    default: break;
    }
}

} // namespace

VkFormat chooseFormat(VkPhysicalDevice device, Format f, std::uint32_t bind) {
    switch (render::resolve(f)) {
    case Format::RGBA8: return firstSupported(device, bind, {VK_FORMAT_R8G8B8A8_UNORM});
    case Format::RGBA16F: return firstSupported(device, bind, {VK_FORMAT_R16G16B16A16_SFLOAT});
    case Format::RGBA32F: return firstSupported(device, bind, {VK_FORMAT_R32G32B32A32_SFLOAT});
    case Format::RG16F: return firstSupported(device, bind, {VK_FORMAT_R16G16_SFLOAT});
    case Format::RG32F: return firstSupported(device, bind, {VK_FORMAT_R32G32_SFLOAT});
    case Format::R8: return firstSupported(device, bind, {VK_FORMAT_R8_UNORM});
    case Format::R16F: return firstSupported(device, bind, {VK_FORMAT_R16_SFLOAT});
    case Format::R32F: return firstSupported(device, bind, {VK_FORMAT_R32_SFLOAT});
    case Format::Depth24:
        return firstSupported(device, bind, {VK_FORMAT_X8_D24_UNORM_PACK32, VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT});
    case Format::Depth32F: return firstSupported(device, bind, {VK_FORMAT_D32_SFLOAT});
    case Format::Depth24Stencil8:
        return firstSupported(device, bind, {VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT});
    default: return VK_FORMAT_UNDEFINED;
    }
}

VkImageAspectFlags aspectsOf(VkFormat f) {
    switch (f) {
    case VK_FORMAT_X8_D24_UNORM_PACK32: case VK_FORMAT_D32_SFLOAT: return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D24_UNORM_S8_UINT: case VK_FORMAT_D32_SFLOAT_S8_UINT:
        return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    default: return VK_IMAGE_ASPECT_COLOR_BIT;
    }
}

VkImageAspectFlags sampledAspect(VkFormat f) {
    const VkImageAspectFlags a = aspectsOf(f);
    return (a & VK_IMAGE_ASPECT_DEPTH_BIT) ? VkImageAspectFlags(VK_IMAGE_ASPECT_DEPTH_BIT) : a;
}

std::uint32_t texelBytes(VkFormat f) {
    switch (f) {
    case VK_FORMAT_R8_UNORM: return 1;
    case VK_FORMAT_R16_SFLOAT: return 2;
    case VK_FORMAT_R8G8B8A8_UNORM: case VK_FORMAT_R16G16_SFLOAT: case VK_FORMAT_R32_SFLOAT: return 4;
    case VK_FORMAT_R16G16B16A16_SFLOAT: case VK_FORMAT_R32G32_SFLOAT: return 8;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
    // A copy of the depth aspect: 24 bits in a 32-bit word, or a float.
    case VK_FORMAT_X8_D24_UNORM_PACK32: case VK_FORMAT_D24_UNORM_S8_UINT: case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT: return 4;
    default: return 0;
    }
}

VkFormat vertexFormat(render::VertexFormat f) {
    using render::VertexFormat;
    switch (f) {
    case VertexFormat::Float1: return VK_FORMAT_R32_SFLOAT;
    case VertexFormat::Float2: return VK_FORMAT_R32G32_SFLOAT;
    case VertexFormat::Float3: return VK_FORMAT_R32G32B32_SFLOAT;
    case VertexFormat::Float4: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case VertexFormat::UByte4: return VK_FORMAT_R8G8B8A8_UINT;
    case VertexFormat::UByte4Norm: return VK_FORMAT_R8G8B8A8_UNORM;
    case VertexFormat::Short2: return VK_FORMAT_R16G16_SINT;
    case VertexFormat::Short2Norm: return VK_FORMAT_R16G16_SNORM;
    case VertexFormat::Short4: return VK_FORMAT_R16G16B16A16_SINT;
    case VertexFormat::Short4Norm: return VK_FORMAT_R16G16B16A16_SNORM;
    case VertexFormat::UShort2: return VK_FORMAT_R16G16_UINT;
    case VertexFormat::UShort2Norm: return VK_FORMAT_R16G16_UNORM;
    case VertexFormat::Int1: return VK_FORMAT_R32_SINT;
    case VertexFormat::Int2: return VK_FORMAT_R32G32_SINT;
    case VertexFormat::Int3: return VK_FORMAT_R32G32B32_SINT;
    case VertexFormat::Int4: return VK_FORMAT_R32G32B32A32_SINT;
    case VertexFormat::UInt1: return VK_FORMAT_R32_UINT;
    case VertexFormat::UInt2: return VK_FORMAT_R32G32_UINT;
    case VertexFormat::UInt3: return VK_FORMAT_R32G32B32_UINT;
    case VertexFormat::UInt4: return VK_FORMAT_R32G32B32A32_UINT;
    default: return VK_FORMAT_UNDEFINED;
    }
}

VkCompareOp compareOp(render::CompareFunc f) {
    using render::CompareFunc;
    switch (f) {
    case CompareFunc::LessEqual: return VK_COMPARE_OP_LESS_OR_EQUAL;
    case CompareFunc::Greater: return VK_COMPARE_OP_GREATER;
    case CompareFunc::GreaterEqual: return VK_COMPARE_OP_GREATER_OR_EQUAL;
    case CompareFunc::Equal: return VK_COMPARE_OP_EQUAL;
    case CompareFunc::NotEqual: return VK_COMPARE_OP_NOT_EQUAL;
    case CompareFunc::Always: return VK_COMPARE_OP_ALWAYS;
    case CompareFunc::Never: return VK_COMPARE_OP_NEVER;
    default: return VK_COMPARE_OP_LESS;
    }
}

VkBlendFactor blendFactor(render::BlendFactor f) {
    using render::BlendFactor;
    switch (f) {
    case BlendFactor::Zero: return VK_BLEND_FACTOR_ZERO;
    case BlendFactor::SrcAlpha: return VK_BLEND_FACTOR_SRC_ALPHA;
    case BlendFactor::OneMinusSrcAlpha: return VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    case BlendFactor::DstColor: return VK_BLEND_FACTOR_DST_COLOR;
    case BlendFactor::SrcColor: return VK_BLEND_FACTOR_SRC_COLOR;
    default: return VK_BLEND_FACTOR_ONE;
    }
}

VkPrimitiveTopology topology(render::Topology t) {
    using render::Topology;
    switch (t) {
    case Topology::TriangleStrip: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
    case Topology::Lines: return VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    case Topology::Points: return VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
    default: return VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    }
}

VkSamplerAddressMode addressMode(render::AddressMode m) {
    using render::AddressMode;
    switch (m) {
    case AddressMode::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case AddressMode::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    case AddressMode::ClampToBorder: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    }
}

void convertTexels(VkFormat vk, const std::byte* src, std::size_t count, render::ReadFormat read, void* out) {
    const std::size_t stride = texelBytes(vk);
    auto* bytes = static_cast<std::uint8_t*>(out);
    auto* floats = static_cast<float*>(out);
    for (std::size_t i = 0; i < count; ++i) {
        float rgba[4];
        decode(vk, src + i * stride, rgba);
        switch (read) {
        case render::ReadFormat::RGBA8:
            for (int c = 0; c < 4; ++c) bytes[i * 4 + c] = std::uint8_t(std::clamp(rgba[c], 0.0f, 1.0f) * 255.0f + 0.5f);
            break;
        case render::ReadFormat::RGBA32F: std::memcpy(floats + i * 4, rgba, 16); break;
        case render::ReadFormat::R32F: floats[i] = rgba[0]; break;
        }
    }
}

std::vector<std::byte> uploadTexels(Format f, VkFormat vk, const void* data, std::size_t count) {
    const std::size_t bytes = count * render::bytesPerTexel(f);
    std::vector<std::byte> out(bytes);
    std::memcpy(out.data(), data, bytes);
    f = render::resolve(f);
    if (f != Format::Depth24 && f != Format::Depth24Stencil8) return out;
    // GL's depth words: Depth24 an unsigned normalised 32-bit value, 24_8 depth in the top 24 bits.
    for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t v;
        std::memcpy(&v, out.data() + 4 * i, 4);
        const std::uint32_t depth24 = v >> 8;
        if (vk == VK_FORMAT_D32_SFLOAT || vk == VK_FORMAT_D32_SFLOAT_S8_UINT) {
            const float d = float(depth24) / float(0xFFFFFFu);
            std::memcpy(out.data() + 4 * i, &d, 4);
        } else {
            std::memcpy(out.data() + 4 * i, &depth24, 4);
        }
    }
    return out;
}

} // namespace rtgi::vulkan
