#include "vulkan/VulkanMemory.h"

#include "vulkan/VulkanInstance.h"

namespace rtgi::vulkan {

VulkanMemory::VulkanMemory(VkPhysicalDevice physical, VkDevice device) : device_(device) {
    vkGetPhysicalDeviceMemoryProperties(physical, &properties_);
}

VkDeviceMemory VulkanMemory::allocate(const VkMemoryRequirements& req, VkMemoryPropertyFlags want) {
    // The first type with every wanted property; for device memory, any allowed type after
    // that (a device whose only memory is host-visible, lavapipe's, still has one).
    std::uint32_t type = UINT32_MAX;
    for (std::uint32_t i = 0; i < properties_.memoryTypeCount && type == UINT32_MAX; ++i)
        if ((req.memoryTypeBits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & want) == want) type = i;
    if (type == UINT32_MAX) {
        error_ = "no memory type with the properties asked for";
        return VK_NULL_HANDLE;
    }
    const VkMemoryAllocateInfo info{.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, .allocationSize = req.size,
                                    .memoryTypeIndex = type};
    VkDeviceMemory memory = VK_NULL_HANDLE;
    if (const VkResult r = vkAllocateMemory(device_, &info, nullptr, &memory); r != VK_SUCCESS) {
        error_ = std::string("vkAllocateMemory: ") + resultName(r);
        return VK_NULL_HANDLE;
    }
    ++allocations_;
    bytes_ += req.size;
    return memory;
}

GpuBuffer VulkanMemory::createBuffer(VkDeviceSize size, VkBufferUsageFlags usage, MemoryKind kind) {
    GpuBuffer b;
    const VkBufferCreateInfo info{.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO, .size = size, .usage = usage,
                                  .sharingMode = VK_SHARING_MODE_EXCLUSIVE};
    if (const VkResult r = vkCreateBuffer(device_, &info, nullptr, &b.buffer); r != VK_SUCCESS) {
        error_ = std::string("vkCreateBuffer: ") + resultName(r);
        return {};
    }
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device_, b.buffer, &req);
    const VkMemoryPropertyFlags want = kind == MemoryKind::Staging
                                           ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                           : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    b.memory = allocate(req, want);
    if (!b.memory && kind == MemoryKind::Device) b.memory = allocate(req, 0);
    if (!b.memory || vkBindBufferMemory(device_, b.buffer, b.memory, 0) != VK_SUCCESS ||
        (kind == MemoryKind::Staging && vkMapMemory(device_, b.memory, 0, VK_WHOLE_SIZE, 0, &b.mapped) != VK_SUCCESS)) {
        if (error_.empty()) error_ = "binding or mapping buffer memory failed";
        b.size = req.size;
        destroy(b);
        return {};
    }
    b.size = req.size;
    return b;
}

GpuImage VulkanMemory::createImage(const VkImageCreateInfo& info) {
    GpuImage i;
    if (const VkResult r = vkCreateImage(device_, &info, nullptr, &i.image); r != VK_SUCCESS) {
        error_ = std::string("vkCreateImage: ") + resultName(r);
        return {};
    }
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, i.image, &req);
    i.memory = allocate(req, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!i.memory) i.memory = allocate(req, 0);
    i.size = req.size;
    if (!i.memory || vkBindImageMemory(device_, i.image, i.memory, 0) != VK_SUCCESS) {
        destroy(i);
        return {};
    }
    return i;
}

void VulkanMemory::destroy(GpuBuffer& b) {
    if (b.buffer) vkDestroyBuffer(device_, b.buffer, nullptr);
    if (b.memory) {
        vkFreeMemory(device_, b.memory, nullptr);   // unmaps too
        --allocations_;
        bytes_ -= b.size;
    }
    b = {};
}

void VulkanMemory::destroy(GpuImage& i) {
    if (i.image) vkDestroyImage(device_, i.image, nullptr);
    if (i.memory) {
        vkFreeMemory(device_, i.memory, nullptr);
        --allocations_;
        bytes_ -= i.size;
    }
    i = {};
}

} // namespace rtgi::vulkan
