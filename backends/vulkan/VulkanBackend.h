#pragma once
// Registers the Vulkan backend as "vulkan" in the backend table (built where the Vulkan
// loader and shaderc are found; see VulkanDriver.h for how it maps the interface):
//
//     auto b = rtgi::render::createBackend("vulkan", {.width = 512, .height = 512});
//     auto b = rtgi::render::createBackend("vulkan", {.specific = rtgi::vulkan::VulkanOptions{.device = 1}});
//
// Headless only for now: BackendOptions::window is refused with an error saying so. The
// Khronos validation layer is on when BackendOptions::debug is (the default, as GL's debug
// output is), or as RTGI_VULKAN_VALIDATION=0/1 says; RTGI_VULKAN_DEVICE=N picks a device.
#include <cstdint>
#include <optional>

namespace rtgi::vulkan {

struct VulkanOptions {
    // The physical device by its index in the loader's list; empty: the first discrete GPU,
    // else the first device that can run rtgi. RTGI_VULKAN_DEVICE overrides it.
    std::optional<std::uint32_t> device;
};

void registerVulkanBackend();

} // namespace rtgi::vulkan
