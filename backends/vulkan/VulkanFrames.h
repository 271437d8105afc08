#pragma once
// Frames in flight: the command buffers the driver records into, their submission, and
// what may be freed once the GPU is done with them.
//
// Two frames are in flight (kFramesInFlight). Each has a command pool with two command
// buffers, a fence, descriptor pools and a list of deferred releases:
//
// - commands(): where every draw, pass, dispatch and transfer goes, in the order the
//   interface's calls came.
// - setup(): uploads of resources being created (initial data, clears of new images,
//   layout transitions). It is submitted just before commands() in the same batch and ends
//   with a full barrier, so nothing recorded in commands() can see a resource before its
//   initial contents, and creating a resource inside an open render pass needs no pass break.
//
// present() submits the frame and moves to the next, waiting only for that frame's fence
// from kFramesInFlight presents ago. flush() submits and waits for the queue to be idle, running
// every frame's deferred releases: readbacks and finish() use it, and record on in the same
// frame afterwards.
//
// defer(release): `release` runs when everything recorded so far has finished on the GPU,
// which is how the driver destroys a resource that a submitted command may still use.
//
// staging(bytes): host-visible memory for an upload recorded in this frame, carved from
// chunks of kStagingChunk bytes (a larger upload gets a chunk of its own) that the frame
// reuses once its fence has signalled: per-draw uniform updates allocate nothing.
#include <volk.h>   // the loader through volk: see VulkanInstance.h

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "vulkan/VulkanMemory.h"

namespace rtgi::vulkan {

class VulkanInstance;
class VulkanMemory;

struct StagingSlice {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    void* data = nullptr;   // null: allocation failed (takeError says why)
};

inline constexpr std::uint32_t kFramesInFlight = 2;
inline constexpr VkDeviceSize kStagingChunk = 4u << 20;

class VulkanFrames {
public:
    VulkanFrames(const VulkanInstance& vk, VulkanMemory& memory, VkDescriptorSetLayout layout);
    ~VulkanFrames();   // waits for the GPU and runs every deferred release
    VulkanFrames(const VulkanFrames&) = delete;
    VulkanFrames& operator=(const VulkanFrames&) = delete;

    VkCommandBuffer commands() const { return frame().commands; }
    VkCommandBuffer setup() { frame().setupUsed = true; return frame().setup; }
    void defer(std::function<void()> release) { frame().releases.push_back(std::move(release)); }
    // A descriptor set of the driver's one layout, valid until this frame's commands finish.
    VkDescriptorSet allocateDescriptorSet();
    StagingSlice staging(VkDeviceSize bytes);

    // Submissions are numbered from 1; the number commands() will have when submitted:
    std::uint64_t recordingSerial() const { return serial_ + 1; }
    bool finished(std::uint64_t serial) const { return serial <= finished_; }
    void present();
    void flush();
    void waitFor(std::uint64_t serial);   // flushes first when `serial` is still being recorded

    // The first failure of a submission or wait since the last call, empty if none.
    std::string takeError();

private:
    struct Frame {
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandBuffer commands = VK_NULL_HANDLE, setup = VK_NULL_HANDLE;
        VkFence fence = VK_NULL_HANDLE;
        std::uint64_t serial = 0;   // of its last submission
        bool setupUsed = false;
        std::vector<VkDescriptorPool> descriptorPools;
        std::size_t poolInUse = 0;
        std::vector<std::function<void()>> releases;
        std::vector<GpuBuffer> stagingChunks;
        std::size_t chunkInUse = 0;
        VkDeviceSize chunkUsed = 0;
    };
    Frame& frame() { return frames_[current_]; }
    const Frame& frame() const { return frames_[current_]; }
    void submit();
    void wait(Frame& f);
    void begin(Frame& f);
    VkDescriptorPool newDescriptorPool();

    VkDevice device_;
    VkQueue queue_;
    VulkanMemory& memory_;
    VkDescriptorSetLayout layout_;
    std::array<Frame, kFramesInFlight> frames_;
    std::uint32_t current_ = 0;
    std::uint64_t serial_ = 0, finished_ = 0;
    std::string error_;
};

// A barrier between everything before it and everything after it (all stages, all memory):
// how the driver keeps the interface's promise that every command sees what earlier ones wrote.
void fullBarrier(VkCommandBuffer cb);

} // namespace rtgi::vulkan
