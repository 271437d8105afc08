// Uploads, copies, mip generation, blits, readbacks and timestamps of the Vulkan driver.
// Images hold GL's row order (row 0 at the bottom, VulkanDriver.h): uploads and readbacks
// reverse rows at the edge, as the GL driver does.
#include "vulkan/VulkanDriver.h"

#include <algorithm>
#include <cstring>

#include "common/RowOrder.h"
#include "vulkan/VulkanFormats.h"
#include "vulkan/VulkanObjects.h"

namespace rtgi::vulkan {
using namespace render;

namespace {

VkExtent3D mipExtent(const TextureRecord& t, std::uint32_t mip) {
    return {std::max(1u, t.width >> mip), std::max(1u, t.height >> mip), 1};
}

// Device writes of copies made visible to the CPU's reads once the fence has signalled.
void hostReadBarrier(VkCommandBuffer cb) {
    const VkMemoryBarrier2 barrier{.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2,
                                   .srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                   .srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT,
                                   .dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT,
                                   .dstAccessMask = VK_ACCESS_2_HOST_READ_BIT};
    const VkDependencyInfo info{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .memoryBarrierCount = 1,
                                .pMemoryBarriers = &barrier};
    vkCmdPipelineBarrier2(cb, &info);
}

} // namespace

// ---- uploads -------------------------------------------------------------------------------

// Every new image goes to GENERAL, where it stays, and starts as zeros (as Mesa's GL gives them).
void VulkanDriver::clearNewImage(Texture& t, VkCommandBuffer cb) {
    const VkImageAspectFlags aspects = aspectsOf(t.format);
    const VkImageSubresourceRange all{aspects, 0, VK_REMAINING_MIP_LEVELS, 0, 1};
    const VkImageMemoryBarrier2 toGeneral{.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2,
                                          .srcStageMask = VK_PIPELINE_STAGE_2_NONE,
                                          .dstStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                                          .dstAccessMask = VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT,
                                          .oldLayout = VK_IMAGE_LAYOUT_UNDEFINED,
                                          .newLayout = VK_IMAGE_LAYOUT_GENERAL,
                                          .srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED,
                                          .image = t.gpu.image,
                                          .subresourceRange = all};
    const VkDependencyInfo dep{.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO, .imageMemoryBarrierCount = 1,
                               .pImageMemoryBarriers = &toGeneral};
    vkCmdPipelineBarrier2(cb, &dep);
    if (aspects & VK_IMAGE_ASPECT_COLOR_BIT) {
        const VkClearColorValue zero{};
        vkCmdClearColorImage(cb, t.gpu.image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &all);
    } else {
        const VkClearDepthStencilValue zero{};
        vkCmdClearDepthStencilImage(cb, t.gpu.image, VK_IMAGE_LAYOUT_GENERAL, &zero, 1, &all);
    }
    fullBarrier(cb);   // the upload that may follow in the same command buffer comes after the clear
}

void VulkanDriver::uploadImage(Texture& t, std::uint32_t mip, const void* data, VkCommandBuffer cb) {
    const VkExtent3D e = mipExtent(t.rec, mip);
    const std::size_t texels = std::size_t(e.width) * e.height;
    const std::vector<std::byte> bottomUp =
        backends::rowsReversed(data, std::size_t(e.width) * bytesPerTexel(t.rec.format), e.height);
    const std::vector<std::byte> texelData = uploadTexels(t.rec.format, t.format, bottomUp.data(), texels);
    const StagingSlice s = frames_->staging(texelData.size());
    if (!s.data) return;
    std::memcpy(s.data, texelData.data(), texelData.size());
    const VkBufferImageCopy region{.bufferOffset = s.offset,
                                   .imageSubresource = {sampledAspect(t.format), mip, 0, 1},
                                   .imageExtent = e};
    vkCmdCopyBufferToImage(cb, s.buffer, t.gpu.image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
}

void VulkanDriver::updateTexture(const TextureRecord& rec, std::uint32_t mip, const void* data) {
    beforeOutsideWork();
    uploadImage(*as<Texture>(rec.native), mip, data, frames_->commands());
    afterOutsideWork();
}

// ---- copies and blits ------------------------------------------------------------------------

void VulkanDriver::blitImage(VkCommandBuffer cb, Texture& src, std::uint32_t srcMip, Texture& dst, std::uint32_t dstMip,
                             VkFilter filter) {
    const VkExtent3D s = mipExtent(src.rec, srcMip), d = mipExtent(dst.rec, dstMip);
    const VkImageBlit region{.srcSubresource = {sampledAspect(src.format), srcMip, 0, 1},
                             .srcOffsets = {{0, 0, 0}, {std::int32_t(s.width), std::int32_t(s.height), 1}},
                             .dstSubresource = {sampledAspect(dst.format), dstMip, 0, 1},
                             .dstOffsets = {{0, 0, 0}, {std::int32_t(d.width), std::int32_t(d.height), 1}}};
    vkCmdBlitImage(cb, src.gpu.image, VK_IMAGE_LAYOUT_GENERAL, dst.gpu.image, VK_IMAGE_LAYOUT_GENERAL, 1, &region,
                   aspectsOf(src.format) & VK_IMAGE_ASPECT_COLOR_BIT ? filter : VK_FILTER_NEAREST);
}

// Each level a linear 2:1 reduction of the one above, as glGenerateMipmap's box filter.
void VulkanDriver::generateMips(const TextureRecord& rec) {
    beforeOutsideWork();
    Texture& t = *as<Texture>(rec.native);
    VkCommandBuffer cb = frames_->commands();
    for (std::uint32_t level = 1; level < t.rec.mipLevels; ++level) {
        blitImage(cb, t, level - 1, t, level, VK_FILTER_LINEAR);
        fullBarrier(cb);
    }
    afterOutsideWork();
}

void VulkanDriver::copyTexture(const TextureRecord& dstRec, const TextureRecord& srcRec) {
    beforeOutsideWork();
    Texture& dst = *as<Texture>(dstRec.native);
    Texture& src = *as<Texture>(srcRec.native);
    VkCommandBuffer cb = frames_->commands();
    if (dst.format == src.format) {
        const VkImageCopy region{.srcSubresource = {aspectsOf(src.format), 0, 0, 1},
                                 .dstSubresource = {aspectsOf(dst.format), 0, 0, 1},
                                 .extent = mipExtent(src.rec, 0)};
        vkCmdCopyImage(cb, src.gpu.image, VK_IMAGE_LAYOUT_GENERAL, dst.gpu.image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
    } else {
        blitImage(cb, src, 0, dst, 0, VK_FILTER_NEAREST);   // one interface format, two device formats (Depth24)
    }
    afterOutsideWork();
}

VulkanDriver::Texture& VulkanDriver::swapChainTexture() {
    if (!swapChain_) {
        TextureRecord rec{.width = std::max(options_.width, 1u), .height = std::max(options_.height, 1u),
                          .format = Format::RGBA8, .bind = Bind::RenderTarget | Bind::ShaderResource};
        swapChain_ = as<Texture>(createTexture({}, rec));
        rec.native = idOf(swapChain_);
        swapChainView_ = as<View>(createView(ViewKind::RenderTarget, {.texture = rec}));
    }
    return *swapChain_;
}

void VulkanDriver::blitToSwapChain(const TextureRecord& rec) {
    Texture& target = swapChainTexture();
    beforeOutsideWork();
    blitImage(frames_->commands(), *as<Texture>(rec.native), 0, target, 0, VK_FILTER_LINEAR);
    afterOutsideWork();
}

// ---- readbacks -------------------------------------------------------------------------------

bool VulkanDriver::readImage(Texture& t, std::uint32_t mip, const Rect& r, ReadFormat format, void* out) {
    const std::uint32_t levelHeight = mipExtent(t.rec, mip).height;
    const std::uint32_t bytes = texelBytes(t.format);
    GpuBuffer staging = memory_->createBuffer(VkDeviceSize(r.width) * r.height * bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                              MemoryKind::Staging);
    if (!staging) {
        fail("readPixels: " + memory_->lastError());
        return false;
    }
    beforeOutsideWork();
    VkCommandBuffer cb = frames_->commands();
    // rect.y counts from the top; the image's rows from the bottom.
    const VkBufferImageCopy region{.imageSubresource = {sampledAspect(t.format), mip, 0, 1},
                                   .imageOffset = {std::int32_t(r.x), std::int32_t(levelHeight - r.y - r.height), 0},
                                   .imageExtent = {r.width, r.height, 1}};
    vkCmdCopyImageToBuffer(cb, t.gpu.image, VK_IMAGE_LAYOUT_GENERAL, staging.buffer, 1, &region);
    hostReadBarrier(cb);
    workSinceBarrier_ = true;
    finish();
    const std::size_t outRow = std::size_t(r.width) * bytesPerPixel(format);
    const auto* src = static_cast<const std::byte*>(staging.mapped);
    for (std::uint32_t row = 0; row < r.height; ++row)
        convertTexels(t.format, src + std::size_t(r.height - 1 - row) * r.width * bytes, r.width, format,
                      static_cast<std::byte*>(out) + row * outRow);
    memory_->destroy(staging);
    return true;
}

bool VulkanDriver::readPixels(const TextureRecord& t, std::uint32_t mip, const Rect& rect, ReadFormat format, void* out) {
    return readImage(*as<Texture>(t.native), mip, rect, format, out);
}

bool VulkanDriver::readSwapChain(void* out) {
    Texture& t = swapChainTexture();
    return readImage(t, 0, {0, 0, t.rec.width, t.rec.height}, ReadFormat::RGBA8, out);
}

bool VulkanDriver::readBuffer(NativeId id, std::size_t offset, std::size_t size, void* out) {
    GpuBuffer staging = memory_->createBuffer(size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryKind::Staging);
    if (!staging) {
        fail("readBuffer: " + memory_->lastError());
        return false;
    }
    beforeOutsideWork();
    VkCommandBuffer cb = frames_->commands();
    const VkBufferCopy region{offset, 0, size};
    vkCmdCopyBuffer(cb, as<Buffer>(id)->gpu.buffer, staging.buffer, 1, &region);
    hostReadBarrier(cb);
    workSinceBarrier_ = true;
    finish();
    std::memcpy(out, staging.mapped, size);
    memory_->destroy(staging);
    return true;
}

// ---- timers ----------------------------------------------------------------------------------
// A timer is a pair of timestamp queries (NativeId = pair + 1), reset from the host before
// each use once the GPU is done with its last one.

NativeId VulkanDriver::createTimerQuery() {
    if (freeTimers_.empty()) {
        fail("createTimerQuery: all " + std::to_string(timerSerials_.size()) + " timers are in use");
        return 0;
    }
    const std::uint32_t pair = freeTimers_.back();
    freeTimers_.pop_back();
    return NativeId(pair) + 1;
}

void VulkanDriver::destroyTimerQuery(NativeId query) { freeTimers_.push_back(std::uint32_t(query - 1)); }

void VulkanDriver::beginTimer(NativeId query) {
    const std::uint32_t pair = std::uint32_t(query - 1);
    const std::uint64_t last = timerSerials_[pair];
    if (last && !frames_->finished(last)) {
        if (last == frames_->recordingSerial()) finish();
        else frames_->waitFor(last);
    }
    vkResetQueryPool(device_, timestamps_, 2 * pair, 2);
    vkCmdWriteTimestamp2(frames_->commands(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps_, 2 * pair);
    timerSerials_[pair] = frames_->recordingSerial();
}

void VulkanDriver::endTimer(NativeId query) {
    const std::uint32_t pair = std::uint32_t(query - 1);
    vkCmdWriteTimestamp2(frames_->commands(), VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timestamps_, 2 * pair + 1);
}

std::optional<std::uint64_t> VulkanDriver::timerResultNs(NativeId query, bool wait) {
    const std::uint32_t pair = std::uint32_t(query - 1);
    if (timerSerials_[pair] == frames_->recordingSerial()) {
        if (!wait) return std::nullopt;   // not even submitted yet
        finish();
    }
    std::uint64_t t[2] = {0, 0};
    const VkResult r = vkGetQueryPoolResults(device_, timestamps_, 2 * pair, 2, sizeof t, t, sizeof t[0],
                                             VK_QUERY_RESULT_64_BIT | (wait ? VK_QUERY_RESULT_WAIT_BIT : 0));
    if (r == VK_NOT_READY) return std::nullopt;
    if (r != VK_SUCCESS) {
        fail(std::string("vkGetQueryPoolResults: ") + resultName(r));
        return std::nullopt;
    }
    const std::uint32_t bits = vk_->timestampValidBits();
    const std::uint64_t mask = bits >= 64 ? ~0ull : (1ull << bits) - 1;
    const std::uint64_t ticks = ((t[1] & mask) - (t[0] & mask)) & mask;
    return std::uint64_t(double(ticks) * double(vk_->properties().limits.timestampPeriod));
}

} // namespace rtgi::vulkan
