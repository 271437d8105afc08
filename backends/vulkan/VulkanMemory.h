#pragma once
// Device memory for the Vulkan driver: one VkDeviceMemory a resource.
//
// Why not a sub-allocator: the engine holds tens to a few hundred buffers and textures at
// once (a frame graph's targets, a scene's meshes and materials), far below the 4096
// allocations every Vulkan device allows (maxMemoryAllocationCount), and most are large
// (render targets, vertex streams), where a sub-allocator saves nothing. One allocation a
// resource makes freeing exact and the device's byte count (bytes()) true at every moment,
// which the soak tests compare against the front's own accounting; the Vulkan Memory
// Allocator, the usual answer, is not a Debian package. The counters below are what would
// show the day that changes (a scene of thousands of small meshes), and that is when a
// block allocator belongs here.
//
//     GpuBuffer b = memory.createBuffer(256, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, MemoryKind::Device);
//     ...
//     memory.destroy(b);
#include <volk.h>   // the loader through volk: see VulkanInstance.h

#include <cstddef>
#include <cstdint>
#include <string>

namespace rtgi::vulkan {

enum class MemoryKind {
    Device,    // what the GPU reads fastest; filled by copies from staging buffers
    Staging,   // host-visible and coherent, mapped for the buffer's whole life
};

struct GpuBuffer {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    void* mapped = nullptr;   // Staging only
    explicit operator bool() const { return buffer != VK_NULL_HANDLE; }
};

struct GpuImage {
    VkImage image = VK_NULL_HANDLE;
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    explicit operator bool() const { return image != VK_NULL_HANDLE; }
};

class VulkanMemory {
public:
    VulkanMemory(VkPhysicalDevice physical, VkDevice device);

    // Empty on failure, with the reason in lastError().
    GpuBuffer createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind);
    GpuImage createImage(const VkImageCreateInfo& info);
    void destroy(GpuBuffer& b);
    void destroy(GpuImage& i);

    std::size_t allocations() const { return allocations_; }
    std::size_t bytes() const { return bytes_; }
    const std::string& lastError() const { return error_; }

private:
    VkDeviceMemory allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want);

    VkDevice device_;
    VkPhysicalDeviceMemoryProperties properties_{};
    std::size_t allocations_ = 0, bytes_ = 0;
    std::string error_;
};

} // namespace rtgi::vulkan
