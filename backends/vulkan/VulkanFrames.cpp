#include "vulkan/VulkanFrames.h"

#include <algorithm>
#include <cstddef>

#include "vulkan/VulkanInstance.h"
#include "vulkan/VulkanShaderCompiler.h"

namespace rtgi::vulkan {
namespace {
constexpr std::uint32_t kSetsPerPool = 256;
}

void fullBarrier(VkCommandBuffer cb) {
    const VkMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                   .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                   .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
                                   .dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                   .dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
    const VkDependencyInfo info{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1,
                                .pMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cb, &info);
}

VulkanFrames::VulkanFrames(const VulkanInstance& vk, VulkanMemory& memory, VkDescriptorSetLayout layout)
    : device_(vk.device()), queue_(vk.queue()), memory_(memory), layout_(layout) {
    for (Frame& f : frames_) {
        const VkCommandPoolCreateInfo pool{.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO,
                                           .flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT,
                                           .queueFamilyIndex = vk.queueFamily()};
        vkCreateCommandPool(device_, &pool, nullptr, &f.pool);
        VkCommandBuffer buffers[2];
        const VkCommandBufferAllocateInfo alloc{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO,
                                                .commandPool = f.pool, .level = VK_COMMAND_BUFFER_LEVEL_PRIMARY,
                                                .commandBufferCount = 2};
        vkAllocateCommandBuffers(device_, &alloc, buffers);
        f.commands = buffers[0];
        f.setup = buffers[1];
        const VkFenceCreateInfo fence{.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO, .flags = VK_FENCE_CREATE_SIGNALED_BIT};
        vkCreateFence(device_, &fence, nullptr, &f.fence);
    }
    begin(frame());
}

VulkanFrames::~VulkanFrames() {
    vkDeviceWaitIdle(device_);
    for (Frame& f : frames_) {
        for (auto& release : f.releases) release();
        for (VkDescriptorPool p : f.descriptorPools) vkDestroyDescriptorPool(device_, p, nullptr);
        for (GpuBuffer& b : f.stagingChunks) memory_.destroy(b);
        vkDestroyFence(device_, f.fence, nullptr);
        vkDestroyCommandPool(device_, f.pool, nullptr);
    }
}

std::string VulkanFrames::takeError() {
    std::string e = std::move(error_);
    error_.clear();
    return e;
}

void VulkanFrames::begin(Frame& f) {
    vkResetCommandPool(device_, f.pool, 0);
    for (VkDescriptorPool p : f.descriptorPools) vkResetDescriptorPool(device_, p, 0);
    f.poolInUse = 0;
    f.chunkInUse = 0;
    f.chunkUsed = 0;
    f.setupUsed = false;
    const VkCommandBufferBeginInfo info{.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO,
                                        .flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT};
    vkBeginCommandBuffer(f.commands, &info);
    vkBeginCommandBuffer(f.setup, &info);
}

void VulkanFrames::submit() {
    Frame& f = frame();
    fullBarrier(f.setup);   // what setup wrote is seen by everything after it
    vkEndCommandBuffer(f.setup);
    vkEndCommandBuffer(f.commands);
    const VkCommandBuffer both[2] = {f.setup, f.commands};
    const VkSubmitInfo info{.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO,
                            .commandBufferCount = f.setupUsed ? 2u : 1u,
                            .pCommandBuffers = f.setupUsed ? both : both + 1};
    vkResetFences(device_, 1, &f.fence);
    if (const VkResult r = vkQueueSubmit(queue_, 1, &info, f.fence); r != VK_SUCCESS && error_.empty())
        error_ = std::string("vkQueueSubmit: ") + resultName(r);
    f.serial = ++serial_;
}

void VulkanFrames::wait(Frame& f) {
    if (f.serial > finished_) {
        if (const VkResult r = vkWaitForFences(device_, 1, &f.fence, VK_TRUE, UINT64_MAX); r != VK_SUCCESS && error_.empty())
            error_ = std::string("vkWaitForFences: ") + resultName(r);
        // A fence signals after every earlier submission to the queue, too.
        finished_ = std::max(finished_, f.serial);
    }
    for (auto& release : f.releases) release();
    f.releases.clear();
}

void VulkanFrames::present() {
    submit();
    current_ = (current_ + 1) % kFramesInFlight;
    wait(frame());
    begin(frame());
}

void VulkanFrames::flush() {
    submit();
    wait(frame());
    // The queue is idle now: what the other frames deferred can go too.
    for (Frame& f : frames_) wait(f);
    begin(frame());
}

void VulkanFrames::waitFor(std::uint64_t serial) {
    if (finished(serial)) return;
    if (serial > serial_) {
        flush();
        return;
    }
    for (Frame& f : frames_)
        if (f.serial >= serial && f.serial <= serial_ && &f != &frame()) {
            vkWaitForFences(device_, 1, &f.fence, VK_TRUE, UINT64_MAX);
            finished_ = std::max(finished_, f.serial);
        }
}

VkDescriptorPool VulkanFrames::newDescriptorPool() {
    const VkDescriptorPoolSize sizes[] = {
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, kSetsPerPool * std::uint32_t(render::kMaxUniformSlots)},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, kSetsPerPool * std::uint32_t(render::kMaxTextureSlots)},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, kSetsPerPool * std::uint32_t(render::kMaxStorageSlots)},
    };
    const VkDescriptorPoolCreateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO,
                                          .maxSets = kSetsPerPool, .poolSizeCount = 3, .pPoolSizes = sizes};
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (const VkResult r = vkCreateDescriptorPool(device_, &info, nullptr, &pool); r != VK_SUCCESS && error_.empty())
        error_ = std::string("vkCreateDescriptorPool: ") + resultName(r);
    return pool;
}

VkDescriptorSet VulkanFrames::allocateDescriptorSet() {
    Frame& f = frame();
    for (;;) {
        if (f.poolInUse == f.descriptorPools.size()) {
            VkDescriptorPool pool = newDescriptorPool();
            if (!pool) return VK_NULL_HANDLE;
            f.descriptorPools.push_back(pool);
        }
        const VkDescriptorSetAllocateInfo info{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO,
                                               .descriptorPool = f.descriptorPools[f.poolInUse],
                                               .descriptorSetCount = 1, .pSetLayouts = &layout_};
        VkDescriptorSet set = VK_NULL_HANDLE;
        const VkResult r = vkAllocateDescriptorSets(device_, &info, &set);
        if (r == VK_SUCCESS) return set;
        if (r != VK_ERROR_OUT_OF_POOL_MEMORY && r != VK_ERROR_FRAGMENTED_POOL) {
            if (error_.empty()) error_ = std::string("vkAllocateDescriptorSets: ") + resultName(r);
            return VK_NULL_HANDLE;
        }
        ++f.poolInUse;   // full: the next one
    }
}

} // namespace rtgi::vulkan

namespace rtgi::vulkan {

StagingSlice VulkanFrames::staging(VkDeviceSize bytes) {
    Frame& f = frame();
    bytes = (bytes + 15) & ~VkDeviceSize(15);   // copies of every format start at a multiple of 16
    while (f.chunkInUse < f.stagingChunks.size() && f.chunkUsed + bytes > f.stagingChunks[f.chunkInUse].size) {
        ++f.chunkInUse;
        f.chunkUsed = 0;
    }
    if (f.chunkInUse == f.stagingChunks.size()) {
        GpuBuffer chunk = memory_.createBuffer(std::max(bytes, kStagingChunk), VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                                               MemoryKind::Staging);
        if (!chunk) {
            if (error_.empty()) error_ = "staging memory: " + memory_.lastError();
            return {};
        }
        f.stagingChunks.push_back(chunk);
        f.chunkUsed = 0;
    }
    GpuBuffer& chunk = f.stagingChunks[f.chunkInUse];
    StagingSlice s{chunk.buffer, f.chunkUsed, static_cast<std::byte*>(chunk.mapped) + f.chunkUsed};
    f.chunkUsed += bytes;
    return s;
}

} // namespace rtgi::vulkan
