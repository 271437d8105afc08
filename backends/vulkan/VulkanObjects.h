#pragma once
// Internal to the Vulkan driver: what its NativeIds point to. A NativeId is the address of
// one of these, made by the driver's create* and deleted by its destroy* (after the GPU is
// done with it: VulkanFrames::defer). The front never sees inside.
#include <map>
#include <string>

#include "vulkan/VulkanDriver.h"

namespace rtgi::vulkan {

struct VulkanDriver::Buffer {
    GpuBuffer gpu;
    VkDeviceSize size = 0;   // as asked for (gpu.size may be larger)
};

struct VulkanDriver::Texture {
    GpuImage gpu;
    VkFormat format = VK_FORMAT_UNDEFINED;
    render::TextureRecord rec;   // native is this object
};

struct VulkanDriver::View {
    VkImageView view = VK_NULL_HANDLE;
    Texture* texture = nullptr;
};

struct VulkanDriver::Sampler {
    VkSampler sampler = VK_NULL_HANDLE;
    std::string key;   // of VulkanDriver::samplers_, which shares equal ones
};

struct VulkanDriver::Program {
    VkShaderModule vertex = VK_NULL_HANDLE, fragment = VK_NULL_HANDLE, compute = VK_NULL_HANDLE;
};

struct VulkanDriver::Pipeline {
    render::PipelineDesc desc;
    Program* program = nullptr;
    std::map<std::string, VkPipeline> variants;   // by attachment formats (VulkanDriver.h)
};

struct VulkanDriver::ComputePipeline {
    VkPipeline pipeline = VK_NULL_HANDLE;
};

template <class T>
T* as(render::NativeId id) { return reinterpret_cast<T*>(static_cast<std::uintptr_t>(id)); }
template <class T>
render::NativeId idOf(T* p) { return render::NativeId(reinterpret_cast<std::uintptr_t>(p)); }

} // namespace rtgi::vulkan
