#include "vulkan/VulkanDriver.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/Error.h"
#include "vulkan/SpirvInterface.h"
#include "vulkan/VulkanFormats.h"
#include "vulkan/VulkanObjects.h"

namespace rtgi::vulkan {
using namespace render;

namespace {

constexpr std::uint32_t kTimerPairs = 1024;

std::string versionString(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
           std::to_string(VK_API_VERSION_PATCH(v));
}

VkBufferUsageFlags bufferUsage(std::uint32_t bind) {
    VkBufferUsageFlags u = VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    if (bind == 0 || (bind & Bind::Vertex)) u |= VK_BUFFER_USAGE_VERTEX_BUFFER_BIT;
    if (bind & Bind::Index) u |= VK_BUFFER_USAGE_INDEX_BUFFER_BIT;
    if (bind & Bind::Uniform) u |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    if (bind & Bind::Storage) u |= VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    return u;
}

std::string samplerKey(const SamplerDesc& d) {
    std::string k;
    for (int v : {int(d.minFilter), int(d.magFilter), int(d.mipFilter), int(d.addressU), int(d.addressV),
                  int(d.maxAnisotropy)})
        k += std::to_string(v) + ",";
    for (float c : d.borderColor) k += std::to_string(c) + ",";
    return k;
}

VkBorderColor fixedBorder(const std::array<float, 4>& c) {
    if (c == std::array<float, 4>{0, 0, 0, 1}) return VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
    if (c == std::array<float, 4>{1, 1, 1, 1}) return VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    if (c == std::array<float, 4>{0, 0, 0, 0}) return VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
    return VK_BORDER_COLOR_FLOAT_CUSTOM_EXT;
}

} // namespace

void VulkanDriver::fail(const std::string& what) {
    if (error_.empty()) error_ = what;
}

std::string VulkanDriver::takeError() {
    std::string e = std::move(error_);
    error_.clear();
    if (e.empty()) e = frames_->takeError();
    return e;
}

VulkanDriver::VulkanDriver(const VulkanDriverOptions& options) : options_(options) {
    vk_ = std::make_unique<VulkanInstance>(options.instance);
    device_ = vk_->device();
    memory_ = std::make_unique<VulkanMemory>(vk_->physicalDevice(), device_);
    const VkPhysicalDeviceProperties& p = vk_->properties();
    info_.backend = "vulkan";
    info_.renderer = p.deviceName;
    info_.version = "Vulkan " + versionString(p.apiVersion) + (vk_->validation() ? ", validation on" : ", validation off");
    info_.limits.maxTextureSize = p.limits.maxImageDimension2D;
    info_.limits.maxRenderTargets = std::min<std::uint32_t>(p.limits.maxColorAttachments, kMaxRenderTargets);
    info_.limits.maxStorageBufferRange = p.limits.maxStorageBufferRange;
    info_.limits.storageBufferOffsetAlignment = std::uint32_t(std::max<VkDeviceSize>(p.limits.minStorageBufferOffsetAlignment, 1));
    for (int i = 0; i < 3; ++i) info_.limits.maxComputeWorkGroups[i] = p.limits.maxComputeWorkGroupCount[i];
    info_.timerQueries = p.limits.timestampComputeAndGraphics && vk_->timestampValidBits() > 0;

    VkDescriptorSetLayoutBinding bindings[kBindingCount];
    for (std::uint32_t b = 0; b < kBindingCount; ++b) {
        const VkDescriptorType type = b < kTextureBinding   ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER
                                      : b < kStorageBinding ? VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER
                                                            : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        bindings[b] = {b, type, 1, VK_SHADER_STAGE_ALL, nullptr};
    }
    const VkDescriptorSetLayoutCreateInfo setInfo{.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO,
                                                  .bindingCount = kBindingCount, .pBindings = bindings};
    vkCreateDescriptorSetLayout(device_, &setInfo, nullptr, &setLayout_);
    const VkPipelineLayoutCreateInfo layoutInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO,
                                                .setLayoutCount = 1, .pSetLayouts = &setLayout_};
    vkCreatePipelineLayout(device_, &layoutInfo, nullptr, &pipelineLayout_);
    const VkPipelineCacheCreateInfo cacheInfo{.sType = VK_STRUCTURE_TYPE_PIPELINE_CACHE_CREATE_INFO};
    vkCreatePipelineCache(device_, &cacheInfo, nullptr, &pipelineCache_);
    const VkQueryPoolCreateInfo queryInfo{.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO,
                                          .queryType = VK_QUERY_TYPE_TIMESTAMP, .queryCount = 2 * kTimerPairs};
    vkCreateQueryPool(device_, &queryInfo, nullptr, &timestamps_);
    vkResetQueryPool(device_, timestamps_, 0, 2 * kTimerPairs);
    for (std::uint32_t i = kTimerPairs; i-- > 0;) freeTimers_.push_back(i);
    timerSerials_.assign(kTimerPairs, 0);
    frames_ = std::make_unique<VulkanFrames>(*vk_, *memory_, setLayout_);

    const SamplerDesc linearClamp{.addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge};
    defaultSamplerRef_ = createSampler(linearClamp);
    defaultSampler_ = defaultSamplerRef_ ? as<Sampler>(defaultSamplerRef_)->sampler : VK_NULL_HANDLE;
    const std::uint8_t zeros[256] = {};
    zeroBuffer_ = as<Buffer>(createBuffer({.size = sizeof zeros, .bind = Bind::Uniform | Bind::Storage,
                                           .initialData = zeros}));
    TextureRecord black{.width = 1, .height = 1, .format = Format::RGBA8, .bind = Bind::ShaderResource};
    zeroTexture_ = as<Texture>(createTexture({.width = 1, .height = 1}, black));
    black.native = idOf(zeroTexture_);
    zeroView_ = as<View>(createView(ViewKind::ShaderResource, {.texture = black}));
    if (!defaultSampler_ || !zeroBuffer_ || !zeroTexture_ || !zeroView_) throw Error("vulkan", "could not create its own resources: " + error_);
}

VulkanDriver::~VulkanDriver() {
    frames_->flush();
    auto dropTexture = [&](View*& view, Texture*& texture) {
        if (view) destroyView(ViewKind::ShaderResource, {.native = idOf(view)});
        if (texture) destroyTexture(idOf(texture));
        view = nullptr;
        texture = nullptr;
    };
    dropTexture(zeroView_, zeroTexture_);
    dropTexture(swapChainView_, swapChain_);
    destroyBuffer(idOf(zeroBuffer_));
    destroySampler(defaultSamplerRef_);
    frames_.reset();   // waits for the GPU, runs every deferred release
    for (auto& [key, s] : samplers_) vkDestroySampler(device_, s.first, nullptr);
    vkDestroyQueryPool(device_, timestamps_, nullptr);
    vkDestroyPipelineCache(device_, pipelineCache_, nullptr);
    vkDestroyPipelineLayout(device_, pipelineLayout_, nullptr);
    vkDestroyDescriptorSetLayout(device_, setLayout_, nullptr);
}

// ---- buffers -------------------------------------------------------------------------

NativeId VulkanDriver::createBuffer(const BufferDesc& desc) {
    auto* b = new Buffer{memory_->createBuffer(desc.size, bufferUsage(desc.bind), MemoryKind::Device), desc.size};
    if (!b->gpu) {
        fail("createBuffer: " + memory_->lastError());
        delete b;
        return 0;
    }
    // New buffers read as zeros (as Mesa's GL gives them), or as their initial data.
    VkCommandBuffer cb = frames_->setup();
    if (desc.initialData) {
        const StagingSlice s = frames_->staging(desc.size);
        if (!s.data) {
            memory_->destroy(b->gpu);
            delete b;
            return 0;
        }
        std::memcpy(s.data, desc.initialData, desc.size);
        const VkBufferCopy region{s.offset, 0, desc.size};
        vkCmdCopyBuffer(cb, s.buffer, b->gpu.buffer, 1, &region);
    } else {
        vkCmdFillBuffer(cb, b->gpu.buffer, 0, VK_WHOLE_SIZE, 0);
    }
    return idOf(b);
}

void VulkanDriver::destroyBuffer(NativeId id) {
    Buffer* b = as<Buffer>(id);
    if (!b) return;
    if (lastSet_.set) lastSet_ = {};   // a new buffer may get this one's handle
    frames_->defer([this, b] {
        memory_->destroy(b->gpu);
        delete b;
    });
}

void VulkanDriver::updateBuffer(NativeId id, std::size_t offset, const void* data, std::size_t size) {
    Buffer* b = as<Buffer>(id);
    const StagingSlice s = frames_->staging(size);
    if (!s.data) return;
    std::memcpy(s.data, data, size);
    beforeOutsideWork();
    const VkBufferCopy region{s.offset, offset, size};
    vkCmdCopyBuffer(frames_->commands(), s.buffer, b->gpu.buffer, 1, &region);
    afterOutsideWork();
}

// ---- textures and views ----------------------------------------------------------------

NativeId VulkanDriver::createTexture(const TextureDesc& desc, const TextureRecord& rec) {
    const std::uint32_t bind = rec.bind ? rec.bind : Bind::ShaderResource;
    const VkFormat format = chooseFormat(vk_->physicalDevice(), rec.format, bind);
    if (format == VK_FORMAT_UNDEFINED) {
        fail(std::string("createTexture: the device has no format for ") + std::string(toString(rec.format)) +
             " with these bind flags");
        return 0;
    }
    VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    if (bind & Bind::RenderTarget) usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
    if (bind & Bind::DepthStencil) usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
    const VkImageCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO, .imageType = VK_IMAGE_TYPE_2D,
                                 .format = format, .extent = {rec.width, rec.height, 1}, .mipLevels = rec.mipLevels,
                                 .arrayLayers = 1, .samples = VK_SAMPLE_COUNT_1_BIT, .tiling = VK_IMAGE_TILING_OPTIMAL,
                                 .usage = usage, .sharingMode = VK_SHARING_MODE_EXCLUSIVE,
                                 .initialLayout = VK_IMAGE_LAYOUT_UNDEFINED};
    auto* t = new Texture{memory_->createImage(info), format, rec};
    if (!t->gpu) {
        fail("createTexture: " + memory_->lastError());
        delete t;
        return 0;
    }
    t->rec.native = idOf(t);
    VkCommandBuffer cb = frames_->setup();
    clearNewImage(*t, cb);
    if (desc.initialData) uploadImage(*t, 0, desc.initialData, cb);
    return idOf(t);
}

void VulkanDriver::destroyTexture(NativeId id) {
    Texture* t = as<Texture>(id);
    if (!t) return;
    frames_->defer([this, t] {
        memory_->destroy(t->gpu);
        delete t;
    });
}

NativeId VulkanDriver::createView(ViewKind kind, const ViewRecord& v) {
    Texture* t = as<Texture>(v.texture.native);
    VkImageAspectFlags aspect = kind == ViewKind::DepthStencil ? aspectsOf(t->format) : sampledAspect(t->format);
    std::uint32_t first = 0, count = 1;
    if (kind == ViewKind::ShaderResource) {
        first = v.firstMip;
        count = std::max(v.mipCount, 1u);
    } else if (kind == ViewKind::RenderTarget) {
        first = v.firstMip;
    }
    const VkImageViewCreateInfo info{.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO, .image = t->gpu.image,
                                     .viewType = VK_IMAGE_VIEW_TYPE_2D, .format = t->format,
                                     .subresourceRange = {aspect, first, count, 0, 1}};
    auto* view = new View{VK_NULL_HANDLE, t};
    if (const VkResult r = vkCreateImageView(device_, &info, nullptr, &view->view); r != VK_SUCCESS) {
        fail(std::string("vkCreateImageView: ") + resultName(r));
        delete view;
        return 0;
    }
    return idOf(view);
}

void VulkanDriver::destroyView(ViewKind, const ViewRecord& v) {
    View* view = as<View>(v.native);
    if (!view) return;
    if (lastSet_.set) lastSet_ = {};
    frames_->defer([this, view] {
        vkDestroyImageView(device_, view->view, nullptr);
        delete view;
    });
}

// ---- samplers ----------------------------------------------------------------------------

NativeId VulkanDriver::createSampler(const SamplerDesc& d) {
    const std::string key = samplerKey(d);
    auto it = samplers_.find(key);
    if (it == samplers_.end()) {
        const bool anisotropic = d.maxAnisotropy > 1 && vk_->features().samplerAnisotropy;
        VkBorderColor border = fixedBorder(d.borderColor);
        if (border == VK_BORDER_COLOR_FLOAT_CUSTOM_EXT && !vk_->features().customBorderColor)
            border = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;   // the nearest the device has
        const VkSamplerCustomBorderColorCreateInfoEXT custom{
            .sType = VK_STRUCTURE_TYPE_SAMPLER_CUSTOM_BORDER_COLOR_CREATE_INFO_EXT,
            .customBorderColor = {.float32 = {d.borderColor[0], d.borderColor[1], d.borderColor[2], d.borderColor[3]}}};
        const VkSamplerCreateInfo info{
            .sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO,
            .pNext = border == VK_BORDER_COLOR_FLOAT_CUSTOM_EXT ? &custom : nullptr,
            .magFilter = d.magFilter == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR,
            .minFilter = d.minFilter == Filter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR,
            .mipmapMode = d.mipFilter == MipFilter::Linear ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST,
            .addressModeU = addressMode(d.addressU),
            .addressModeV = addressMode(d.addressV),
            .addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
            .anisotropyEnable = anisotropic,
            .maxAnisotropy = anisotropic ? std::min(float(d.maxAnisotropy), vk_->properties().limits.maxSamplerAnisotropy) : 1.0f,
            .minLod = 0.0f,
            // MipFilter::None reads the view's first level only, as GL's non-mipmap filters do.
            .maxLod = d.mipFilter == MipFilter::None ? 0.0f : VK_LOD_CLAMP_NONE,
            .borderColor = border};
        VkSampler s = VK_NULL_HANDLE;
        if (const VkResult r = vkCreateSampler(device_, &info, nullptr, &s); r != VK_SUCCESS) {
            fail(std::string("vkCreateSampler: ") + resultName(r));
            return 0;
        }
        it = samplers_.emplace(key, std::make_pair(s, 0u)).first;
    }
    ++it->second.second;
    return idOf(new Sampler{it->second.first, key});
}

void VulkanDriver::destroySampler(NativeId id) {
    Sampler* s = as<Sampler>(id);
    if (!s) return;
    auto it = samplers_.find(s->key);
    if (it != samplers_.end() && --it->second.second == 0) {
        VkSampler vks = it->second.first;
        samplers_.erase(it);
        if (lastSet_.set) lastSet_ = {};
        frames_->defer([this, vks] { vkDestroySampler(device_, vks, nullptr); });
    }
    delete s;
}

// ---- programs ------------------------------------------------------------------------------

NativeId VulkanDriver::createProgram(const ProgramDesc& desc, std::string& errorLog) {
    auto module = [&](const std::vector<std::uint32_t>& words) {
        const VkShaderModuleCreateInfo info{.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO,
                                            .codeSize = words.size() * 4, .pCode = words.data()};
        VkShaderModule m = VK_NULL_HANDLE;
        if (const VkResult r = vkCreateShaderModule(device_, &info, nullptr, &m); r != VK_SUCCESS)
            errorLog += std::string("vkCreateShaderModule: ") + resultName(r) + "\n";
        return m;
    };
    auto* p = new Program;
    if (!desc.computeSource.empty()) {
        SpirvModule cs = compiler_.compile(ShaderStage::Compute, desc.computeSource, desc.computeName, desc.computeIncludes);
        errorLog = cs.errors;
        if (errorLog.empty()) p->compute = module(cs.words);
    } else {
        SpirvModule vs = compiler_.compile(ShaderStage::Vertex, desc.vertexSource, desc.vertexName, desc.vertexIncludes);
        SpirvModule fs =
            compiler_.compile(ShaderStage::Fragment, desc.fragmentSource, desc.fragmentName, desc.fragmentIncludes);
        errorLog = vs.errors + fs.errors;
        if (errorLog.empty()) {
            const std::string link = matchLocationsByName(vs.words, fs.words);
            if (!link.empty()) errorLog = (desc.fragmentName.empty() ? "fragment shader" : desc.fragmentName) + ": " + link + "\n";
        }
        if (errorLog.empty()) {
            p->vertex = module(vs.words);
            p->fragment = module(fs.words);
        }
    }
    if (!errorLog.empty()) {
        destroyProgram(idOf(p));
        return 0;
    }
    return idOf(p);
}

void VulkanDriver::destroyProgram(NativeId id) {
    Program* p = as<Program>(id);
    if (!p) return;
    // Pipelines made from it hold their own copy of the code: modules may go at once.
    for (VkShaderModule m : {p->vertex, p->fragment, p->compute})
        if (m) vkDestroyShaderModule(device_, m, nullptr);
    delete p;
}

// Graphics pipelines are compiled at their first draw (VulkanPipelines.cpp).
NativeId VulkanDriver::createPipeline(const PipelineDesc& desc, NativeId program) {
    return idOf(new Pipeline{desc, as<Program>(program), {}});
}

void VulkanDriver::destroyPipeline(NativeId id) {
    Pipeline* p = as<Pipeline>(id);
    if (!p) return;
    for (auto& [key, vkp] : p->variants) {
        if (boundPipeline_ == vkp) boundPipeline_ = VK_NULL_HANDLE;
        frames_->defer([this, pipeline = vkp] { vkDestroyPipeline(device_, pipeline, nullptr); });
    }
    delete p;
}

NativeId VulkanDriver::createComputePipeline(const ComputePipelineDesc&, NativeId program) {
    const VkComputePipelineCreateInfo info{
        .sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO,
        .stage = {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_COMPUTE_BIT,
                  .module = as<Program>(program)->compute, .pName = "main"},
        .layout = pipelineLayout_};
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (const VkResult r = vkCreateComputePipelines(device_, pipelineCache_, 1, &info, nullptr, &pipeline); r != VK_SUCCESS) {
        fail(std::string("vkCreateComputePipelines: ") + resultName(r));
        return 0;
    }
    return idOf(new ComputePipeline{pipeline});
}

void VulkanDriver::destroyComputePipeline(NativeId id) {
    ComputePipeline* p = as<ComputePipeline>(id);
    if (!p) return;
    if (boundPipeline_ == p->pipeline) boundPipeline_ = VK_NULL_HANDLE;
    frames_->defer([this, pipeline = p->pipeline] { vkDestroyPipeline(device_, pipeline, nullptr); });
    delete p;
}

// ---- frames ----------------------------------------------------------------------------------

void VulkanDriver::present() {
    frames_->present();
    boundPipeline_ = VK_NULL_HANDLE;   // a new command buffer binds nothing
    lastSet_ = {};
}

void VulkanDriver::finish() {
    const bool open = pass_.rendering;
    if (open) suspendPass();
    frames_->flush();
    boundPipeline_ = VK_NULL_HANDLE;
    lastSet_ = {};
    workSinceBarrier_ = false;
    if (open) resumePass();
}

} // namespace rtgi::vulkan
