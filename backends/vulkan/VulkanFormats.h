#pragma once
// The render interface's formats and states in Vulkan's terms, and the CPU conversions that
// readbacks and depth uploads need.
//
// Colour formats map one to one. Depth24 has no single Vulkan format every device supports,
// so the first of X8_D24_UNORM_PACK32, D24_UNORM_S8_UINT, D32_SFLOAT the device can render and
// sample is taken (and Depth24Stencil8 picks from D24_UNORM_S8_UINT, D32_SFLOAT_S8_UINT); the
// conversions below read whichever it was.
//
// Readbacks convert on the CPU, as glReadPixels does: any colour format to RGBA8 (clamped,
// rounded), RGBA32F or R32F; channels a format lacks read as G = B = 0, A = 1; depth reads
// as R32F in [0, 1].
#include <volk.h>   // the loader through volk: see VulkanInstance.h

#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/Descriptions.h"

namespace rtgi::vulkan {

// The device's format for `f` (resolved, never Default), or VK_FORMAT_UNDEFINED when it has
// none that does what `bind` asks (Bind::ShaderResource, RenderTarget, DepthStencil).
VkFormat chooseFormat(VkPhysicalDevice device, render::Format f, std::uint32_t bind);
VkImageAspectFlags aspectsOf(VkFormat f);          // every aspect the format has
VkImageAspectFlags sampledAspect(VkFormat f);      // depth alone for depth-stencil formats
std::uint32_t texelBytes(VkFormat f);              // of a copy of its colour or depth aspect

VkFormat vertexFormat(render::VertexFormat f);
VkCompareOp compareOp(render::CompareFunc f);
VkBlendFactor blendFactor(render::BlendFactor f);
VkPrimitiveTopology topology(render::Topology t);
VkSamplerAddressMode addressMode(render::AddressMode m);

// `count` texels of `src` (as the copy of format `vk` gives them) into `out` as `read`.
void convertTexels(VkFormat vk, const std::byte* src, std::size_t count, render::ReadFormat read, void* out);
// Level data as the interface gives it (render::bytesPerTexel of `f` a texel; Depth24 as
// GL's 32-bit unsigned normalised, Depth24Stencil8 as GL's 24_8) in the layout a copy into
// format `vk`'s colour or depth aspect wants.
std::vector<std::byte> uploadTexels(render::Format f, VkFormat vk, const void* data, std::size_t count);

} // namespace rtgi::vulkan
