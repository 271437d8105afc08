// Render passes, pipelines, descriptor sets, draws and dispatches of the Vulkan driver, and
// the barriers that order them (VulkanDriver.h says which and why).
#include "vulkan/VulkanDriver.h"

#include "vulkan/VulkanFormats.h"
#include "vulkan/VulkanObjects.h"

namespace rtgi::vulkan {
using namespace render;

namespace {

VkAttachmentLoadOp loadOp(LoadAction a) {
    switch (a) {
    case LoadAction::Clear: return VK_ATTACHMENT_LOAD_OP_CLEAR;
    case LoadAction::DontCare: return VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    default: return VK_ATTACHMENT_LOAD_OP_LOAD;
    }
}

bool sameBuffer(const BoundBuffer& a, const BoundBuffer& b) {
    return a.native == b.native && a.offset == b.offset && a.size == b.size;
}

bool sameBindings(const ShaderBindings& a, const ShaderBindings& b) {
    for (std::size_t i = 0; i < kMaxUniformSlots; ++i)
        if (!sameBuffer(a.uniformBuffers[i], b.uniformBuffers[i])) return false;
    for (std::size_t i = 0; i < kMaxStorageSlots; ++i)
        if (!sameBuffer(a.storageBuffers[i], b.storageBuffers[i])) return false;
    for (std::size_t i = 0; i < kMaxTextureSlots; ++i)
        if (a.textures[i].view != b.textures[i].view || a.textures[i].sampler != b.textures[i].sampler) return false;
    return true;
}

} // namespace

// ---- ordering ------------------------------------------------------------------------------

void VulkanDriver::barrier() {
    if (!workSinceBarrier_) return;
    fullBarrier(frames_->commands());
    workSinceBarrier_ = false;
}

void VulkanDriver::beforeOutsideWork() {
    if (pass_.rendering) suspendPass();
    barrier();
}

void VulkanDriver::afterOutsideWork() {
    workSinceBarrier_ = true;
    if (pass_.open) {
        barrier();
        resumePass();
    }
}

// ---- passes ----------------------------------------------------------------------------------

void VulkanDriver::beginRenderPass(const RenderPassRecord& p) {
    beforeOutsideWork();
    pass_ = {};
    pass_.open = true;
    pass_.record = p;
    pass_.colorCount = p.swapChain ? 1 : p.targets.colorCount;
    for (std::uint32_t i = 0; i < pass_.colorCount; ++i) {
        const Texture& t = p.swapChain ? swapChainTexture() : *as<View>(p.targets.colors[i].native)->texture;
        pass_.colorFormats[i] = t.format;
        pass_.formatKey += std::to_string(int(t.format)) + ",";
    }
    if (!p.swapChain && p.targets.hasDepth) pass_.depthFormat = as<View>(p.targets.depth.native)->texture->format;
    pass_.formatKey += "d" + std::to_string(int(pass_.depthFormat));
    pass_.viewport = {0, 0, p.targets.width, p.targets.height, 0.0f, 1.0f};
    beginRendering(false);
}

void VulkanDriver::beginRendering(bool resume) {
    const RenderPassRecord& p = pass_.record;
    VkRenderingAttachmentInfo colors[kMaxRenderTargets];
    for (std::uint32_t i = 0; i < pass_.colorCount; ++i) {
        const ClearColor& c = p.colors[i].clear;
        // A suspended pass keeps what it drew: every segment stores, and later ones load.
        colors[i] = {.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                     .imageView = p.swapChain ? swapChainView_->view : as<View>(p.targets.colors[i].native)->view,
                     .imageLayout = VK_IMAGE_LAYOUT_GENERAL,
                     .loadOp = resume ? VK_ATTACHMENT_LOAD_OP_LOAD : loadOp(p.colors[i].load),
                     .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                     .clearValue = {.color = {.float32 = {c.r, c.g, c.b, c.a}}}};
    }
    VkRenderingAttachmentInfo depth{};
    const bool hasDepth = pass_.depthFormat != VK_FORMAT_UNDEFINED;
    if (hasDepth)
        depth = {.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO,
                 .imageView = as<View>(p.targets.depth.native)->view,
                 .imageLayout = VK_IMAGE_LAYOUT_GENERAL,
                 .loadOp = resume ? VK_ATTACHMENT_LOAD_OP_LOAD : loadOp(p.depthLoad),
                 .storeOp = VK_ATTACHMENT_STORE_OP_STORE,
                 .clearValue = {.depthStencil = {std::clamp(p.clearDepth, 0.0f, 1.0f), p.clearStencil}}};
    const bool hasStencil = hasDepth && (aspectsOf(pass_.depthFormat) & VK_IMAGE_ASPECT_STENCIL_BIT);
    const VkRenderingInfo info{.sType = VK_STRUCTURE_TYPE_RENDERING_INFO,
                               .renderArea = {{0, 0}, {p.targets.width, p.targets.height}},
                               .layerCount = 1,
                               .colorAttachmentCount = pass_.colorCount,
                               .pColorAttachments = colors,
                               .pDepthAttachment = hasDepth ? &depth : nullptr,
                               .pStencilAttachment = hasStencil ? &depth : nullptr};
    vkCmdBeginRendering(frames_->commands(), &info);
    pass_.rendering = true;
    applyViewport();
}

void VulkanDriver::suspendPass() {
    if (!pass_.rendering) return;
    vkCmdEndRendering(frames_->commands());
    pass_.rendering = false;
    workSinceBarrier_ = true;
}

void VulkanDriver::resumePass() {
    if (pass_.open && !pass_.rendering) beginRendering(true);
}

// StoreAction::DontCare is not passed on: a pass may have been suspended and resumed, and
// only its last segment could discard. Keeping the contents is one of the values "undefined"
// allows, as on GL without glInvalidateFramebuffer.
void VulkanDriver::endRenderPass() {
    suspendPass();
    pass_ = {};
}

void VulkanDriver::setViewport(const Viewport& v) {
    pass_.viewport = v;
    applyViewport();
}

void VulkanDriver::applyViewport() {
    const Viewport& v = pass_.viewport;
    const VkViewport vp{float(v.x), float(v.y), float(v.width), float(v.height), v.minDepth, v.maxDepth};
    const VkRect2D scissor{{0, 0}, {pass_.record.targets.width, pass_.record.targets.height}};
    vkCmdSetViewport(frames_->commands(), 0, 1, &vp);
    vkCmdSetScissor(frames_->commands(), 0, 1, &scissor);
}

// ---- pipelines -------------------------------------------------------------------------------

VkPipeline VulkanDriver::graphicsPipeline(Pipeline& p) {
    if (auto it = p.variants.find(pass_.formatKey); it != p.variants.end()) return it->second;
    const PipelineDesc& d = p.desc;
    const VkPipelineShaderStageCreateInfo stages[2] = {
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_VERTEX_BIT,
         .module = p.program->vertex, .pName = "main"},
        {.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, .stage = VK_SHADER_STAGE_FRAGMENT_BIT,
         .module = p.program->fragment, .pName = "main"}};

    VkVertexInputBindingDescription bindings[kMaxVertexBuffers];
    VkVertexInputAttributeDescription attributes[kMaxVertexAttributes];
    std::uint32_t bindingCount = 0, attributeCount = 0;
    for (std::uint32_t b = 0; b < kMaxVertexBuffers; ++b)
        if (d.layout.buffers[b].stride)
            bindings[bindingCount++] = {b, d.layout.buffers[b].stride,
                                        d.layout.buffers[b].perInstance ? VK_VERTEX_INPUT_RATE_INSTANCE
                                                                        : VK_VERTEX_INPUT_RATE_VERTEX};
    for (const VertexAttribute& a : d.layout.attributes)
        if (a.format != VertexFormat::None) attributes[attributeCount++] = {a.location, a.buffer, vertexFormat(a.format), a.offset};
    const VkPipelineVertexInputStateCreateInfo vertexInput{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO,
        .vertexBindingDescriptionCount = bindingCount, .pVertexBindingDescriptions = bindings,
        .vertexAttributeDescriptionCount = attributeCount, .pVertexAttributeDescriptions = attributes};
    const VkPipelineInputAssemblyStateCreateInfo assembly{.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO,
                                                          .topology = topology(d.topology)};
    // GL's clip-space depth, [-w, w]: the shaders and projection matrices stay GL's.
    const VkPipelineViewportDepthClipControlCreateInfoEXT clip{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_DEPTH_CLIP_CONTROL_CREATE_INFO_EXT, .negativeOneToOne = VK_TRUE};
    const VkPipelineViewportStateCreateInfo viewport{.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO,
                                                     .pNext = &clip, .viewportCount = 1, .scissorCount = 1};
    const bool bias = d.raster.depthBias != 0.0f || d.raster.slopeScaledDepthBias != 0.0f;
    const VkPipelineRasterizationStateCreateInfo raster{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO,
        .polygonMode = d.raster.wireframe && vk_->features().fillModeNonSolid ? VK_POLYGON_MODE_LINE : VK_POLYGON_MODE_FILL,
        .cullMode = VkCullModeFlags(d.raster.cull == CullMode::None    ? VK_CULL_MODE_NONE
                                    : d.raster.cull == CullMode::Front ? VK_CULL_MODE_FRONT_BIT
                                                                       : VK_CULL_MODE_BACK_BIT),
        // Rendering in GL's row order mirrors the winding Vulkan computes (VulkanDriver.h).
        .frontFace = d.raster.frontClockwise ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE,
        .depthBiasEnable = bias,
        .depthBiasConstantFactor = d.raster.depthBias,
        .depthBiasSlopeFactor = d.raster.slopeScaledDepthBias,
        .lineWidth = 1.0f};
    const VkPipelineMultisampleStateCreateInfo multisample{.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO,
                                                           .rasterizationSamples = VK_SAMPLE_COUNT_1_BIT};
    // As in GL, a pass without a depth test writes no depth either.
    const bool depthTest = d.depth.test != Toggle::Off && pass_.depthFormat != VK_FORMAT_UNDEFINED;
    const VkPipelineDepthStencilStateCreateInfo depth{.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO,
                                                      .depthTestEnable = depthTest,
                                                      .depthWriteEnable = depthTest && d.depth.write != Toggle::Off,
                                                      .depthCompareOp = compareOp(d.depth.compare)};
    VkPipelineColorBlendAttachmentState blend[kMaxRenderTargets];
    for (auto& b : blend)
        b = {.blendEnable = d.blend.enabled,
             .srcColorBlendFactor = blendFactor(d.blend.src), .dstColorBlendFactor = blendFactor(d.blend.dst),
             .colorBlendOp = VK_BLEND_OP_ADD,
             .srcAlphaBlendFactor = blendFactor(d.blend.src), .dstAlphaBlendFactor = blendFactor(d.blend.dst),
             .alphaBlendOp = VK_BLEND_OP_ADD,
             .colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_B_BIT |
                               VK_COLOR_COMPONENT_A_BIT};
    const VkPipelineColorBlendStateCreateInfo blendState{.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO,
                                                         .attachmentCount = pass_.colorCount, .pAttachments = blend};
    const VkDynamicState dynamic[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    const VkPipelineDynamicStateCreateInfo dynamicState{.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO,
                                                        .dynamicStateCount = 2, .pDynamicStates = dynamic};
    const bool stencil = aspectsOf(pass_.depthFormat) & VK_IMAGE_ASPECT_STENCIL_BIT;
    const VkPipelineRenderingCreateInfo rendering{
        .sType = VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO,
        .colorAttachmentCount = pass_.colorCount, .pColorAttachmentFormats = pass_.colorFormats,
        .depthAttachmentFormat = pass_.depthFormat,
        .stencilAttachmentFormat = stencil && pass_.depthFormat != VK_FORMAT_UNDEFINED ? pass_.depthFormat : VK_FORMAT_UNDEFINED};
    const VkGraphicsPipelineCreateInfo info{.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO,
                                            .pNext = &rendering,
                                            .stageCount = 2, .pStages = stages,
                                            .pVertexInputState = &vertexInput,
                                            .pInputAssemblyState = &assembly,
                                            .pViewportState = &viewport,
                                            .pRasterizationState = &raster,
                                            .pMultisampleState = &multisample,
                                            .pDepthStencilState = &depth,
                                            .pColorBlendState = &blendState,
                                            .pDynamicState = &dynamicState,
                                            .layout = pipelineLayout_};
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (const VkResult r = vkCreateGraphicsPipelines(device_, pipelineCache_, 1, &info, nullptr, &pipeline); r != VK_SUCCESS) {
        fail(std::string("vkCreateGraphicsPipelines (") + d.label + "): " + resultName(r));
        return VK_NULL_HANDLE;
    }
    p.variants.emplace(pass_.formatKey, pipeline);
    return pipeline;
}

// ---- descriptor sets ---------------------------------------------------------------------------

VkDescriptorSet VulkanDriver::descriptorSet(const ShaderBindings& b) {
    if (lastSet_.set && lastSet_.serial == frames_->recordingSerial() && sameBindings(b, lastSet_.bindings))
        return lastSet_.set;
    VkDescriptorSet set = frames_->allocateDescriptorSet();
    if (!set) return VK_NULL_HANDLE;
    VkDescriptorBufferInfo buffers[kMaxUniformSlots + kMaxStorageSlots];
    VkDescriptorImageInfo images[kMaxTextureSlots];
    VkWriteDescriptorSet writes[kBindingCount];
    const VkDeviceSize maxUniformRange = vk_->properties().limits.maxUniformBufferRange;
    auto bufferInfo = [&](const BoundBuffer& bound, bool uniform) -> VkDescriptorBufferInfo {
        if (!bound.native) return {zeroBuffer_->gpu.buffer, 0, VK_WHOLE_SIZE};
        const Buffer* buf = as<Buffer>(bound.native);
        VkDeviceSize range = bound.size ? bound.size : buf->size - bound.offset;
        if (uniform) range = std::min(range, maxUniformRange);   // a shader's block reads its start
        return {buf->gpu.buffer, bound.offset, range};
    };
    for (std::uint32_t i = 0; i < kBindingCount; ++i)
        writes[i] = {.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET, .dstSet = set, .dstBinding = i, .descriptorCount = 1};
    for (std::uint32_t i = 0; i < kMaxUniformSlots; ++i) {
        buffers[i] = bufferInfo(b.uniformBuffers[i], true);
        writes[kUniformBinding + i].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[kUniformBinding + i].pBufferInfo = &buffers[i];
    }
    for (std::uint32_t i = 0; i < kMaxStorageSlots; ++i) {
        buffers[kMaxUniformSlots + i] = bufferInfo(b.storageBuffers[i], false);
        writes[kStorageBinding + i].descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        writes[kStorageBinding + i].pBufferInfo = &buffers[kMaxUniformSlots + i];
    }
    for (std::uint32_t i = 0; i < kMaxTextureSlots; ++i) {
        const BoundTexture& t = b.textures[i];
        images[i] = {t.view && t.sampler ? as<Sampler>(t.sampler)->sampler : defaultSampler_,
                     t.view ? as<View>(t.view)->view : zeroView_->view, VK_IMAGE_LAYOUT_GENERAL};
        writes[kTextureBinding + i].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[kTextureBinding + i].pImageInfo = &images[i];
    }
    vkUpdateDescriptorSets(device_, kBindingCount, writes, 0, nullptr);
    lastSet_ = {b, set, frames_->recordingSerial()};
    return set;
}

// ---- draws and dispatches ----------------------------------------------------------------------

void VulkanDriver::draw(const DrawState& s, const DrawCall& c) {
    VkCommandBuffer cb = frames_->commands();
    if (pass_.storageWritten) {   // what the previous draw's fragments stored is read after a barrier
        suspendPass();
        barrier();
        resumePass();
        pass_.storageWritten = false;
    }
    Pipeline& p = *as<Pipeline>(s.pipeline);
    const VkPipeline pipeline = graphicsPipeline(p);
    const VkDescriptorSet set = descriptorSet(s.bindings);
    if (!pipeline || !set) return;
    if (boundPipeline_ != pipeline) {
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        boundPipeline_ = pipeline;
    }
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelineLayout_, 0, 1, &set, 0, nullptr);
    const VertexLayout& layout = p.desc.layout;
    for (std::uint32_t b = 0; b < kMaxVertexBuffers; ++b) {
        if (!layout.buffers[b].stride || !s.vertexBuffers[b].native) continue;
        const VkDeviceSize offset = s.vertexBuffers[b].offset +
                                    (layout.buffers[b].perInstance ? VkDeviceSize(c.firstInstance) * layout.buffers[b].stride : 0);
        const VkBuffer buffer = as<Buffer>(s.vertexBuffers[b].native)->gpu.buffer;
        vkCmdBindVertexBuffers(cb, b, 1, &buffer, &offset);
    }
    if (c.indexed) {
        vkCmdBindIndexBuffer(cb, as<Buffer>(s.indexBuffer.native)->gpu.buffer, s.indexBuffer.offset,
                             s.indexType == IndexType::UInt16 ? VK_INDEX_TYPE_UINT16 : VK_INDEX_TYPE_UINT32);
        vkCmdDrawIndexed(cb, c.count, c.instanceCount, c.first, c.baseVertex, 0);
    } else {
        vkCmdDraw(cb, c.count, c.instanceCount, c.first, 0);
    }
    pass_.storageWritten = s.bindings.anyStorage();
    workSinceBarrier_ = true;
}

void VulkanDriver::dispatch(const DispatchState& s, const std::uint32_t groups[3]) {
    beforeOutsideWork();
    VkCommandBuffer cb = frames_->commands();
    const VkPipeline pipeline = as<ComputePipeline>(s.pipeline)->pipeline;
    const VkDescriptorSet set = descriptorSet(s.bindings);
    if (!set) return;
    if (boundPipeline_ != pipeline) {
        vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline);
        boundPipeline_ = pipeline;
    }
    vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_COMPUTE, pipelineLayout_, 0, 1, &set, 0, nullptr);
    vkCmdDispatch(cb, groups[0], groups[1], groups[2]);
    workSinceBarrier_ = true;
}

} // namespace rtgi::vulkan
