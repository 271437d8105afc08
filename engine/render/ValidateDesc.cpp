#include "render/ValidateDesc.h"

#include <algorithm>
#include <bit>
#include <string>

namespace rtgi::render {
namespace {

std::string describe(const std::string& label, const char* kind) {
    return label.empty() ? std::string(kind) : std::string(kind) + " '" + label + "'";
}

template <class E>
constexpr bool inEnum(E value) {
    return std::size_t(value) < std::size_t(E::Count);
}

} // namespace

std::uint32_t bufferBindFlags(const BufferDesc& desc) { return desc.bind == 0 ? std::uint32_t(Bind::Vertex) : desc.bind; }

bool validateBufferDesc(const BufferDesc& desc, CValidation& out) {
    static_assert(std::size_t(BufferUsage::Count) == 3, "a BufferUsage was added: check it here and in every backend");
    static_assert(Bind::kBufferFlags == 0x47 && Bind::kTextureFlags == 0x38,
                  "a Bind flag was added: say here whether buffers may carry it");
    const std::string name = describe(desc.label, "buffer");
    if (desc.size == 0) return out.fail(ValidationError::BufferSizeZero, name + " has size 0");
    if (!inEnum(desc.usage)) return out.fail(ValidationError::BufferUsage, name + " has an unknown usage");
    if (bufferBindFlags(desc) & ~Bind::kBufferFlags)
        return out.fail(ValidationError::BufferBindInvalid, name + " has texture bind flags");
    return true;
}

TextureRecord describeTexture(const TextureDesc& desc) {
    TextureRecord rec;
    rec.width = desc.width;
    rec.height = desc.height;
    rec.format = resolve(desc.format);
    rec.bind = desc.bind == 0 ? std::uint32_t(Bind::ShaderResource) : desc.bind;
    const auto full = std::uint32_t(std::bit_width(std::max(desc.width, desc.height)));
    rec.mipLevels = desc.mipLevels == 0 ? 1 : desc.mipLevels == kFullMipChain ? full : desc.mipLevels;
    return rec;
}

bool validateTextureDesc(const TextureDesc& desc, const DeviceLimits& limits, CValidation& out) {
    static_assert(std::size_t(Format::Count) == 12,
                  "a Format was added: check isDepthFormat/isColorFormat here and in every backend");
    const std::string name = describe(desc.label, "texture");
    if (desc.width == 0 || desc.height == 0 || desc.width > limits.maxTextureSize || desc.height > limits.maxTextureSize)
        return out.fail(ValidationError::TextureSize, name + " size " + std::to_string(desc.width) + "x" +
                                                          std::to_string(desc.height) + " is outside 1.." +
                                                          std::to_string(limits.maxTextureSize));
    if (!inEnum(desc.format)) return out.fail(ValidationError::TextureFormat, name + " has an unknown format");
    const TextureRecord rec = describeTexture(desc);
    const auto full = std::uint32_t(std::bit_width(std::max(desc.width, desc.height)));
    if (rec.mipLevels > full)
        return out.fail(ValidationError::TextureMipLevels,
                        name + " asks for " + std::to_string(rec.mipLevels) + " mip levels; at most " + std::to_string(full));
    if (rec.bind & ~Bind::kTextureFlags) return out.fail(ValidationError::TextureBindInvalid, name + " has buffer bind flags");
    const bool depth = isDepthFormat(rec.format);
    if ((depth && (rec.bind & Bind::RenderTarget)) || (!depth && (rec.bind & Bind::DepthStencil)))
        return out.fail(ValidationError::TextureBindFormat, name + ": format " + std::string(toString(rec.format)) +
                                                                " cannot be bound as " +
                                                                (depth ? "a render target" : "a depth target"));
    return true;
}

bool validateViewDesc(ViewKind kind, const TextureRecord& texture, std::string_view textureName,
                      std::uint32_t firstMip, std::uint32_t mipCount, CValidation& out) {
    static_assert(std::size_t(ViewKind::Count) == 3, "a ViewKind was added: say here which formats and flags it needs");
    const std::string name(textureName);
    const bool depth = isDepthFormat(texture.format);
    std::uint32_t needed = 0;
    switch (kind) {
    case ViewKind::RenderTarget: needed = Bind::RenderTarget; break;
    case ViewKind::DepthStencil: needed = Bind::DepthStencil; break;
    case ViewKind::ShaderResource: needed = Bind::ShaderResource; break;
    case ViewKind::Count: break;
    }
    if ((kind == ViewKind::RenderTarget && depth) || (kind == ViewKind::DepthStencil && !depth))
        return out.fail(ValidationError::ViewFormatMismatch,
                        std::string(kind == ViewKind::RenderTarget ? "render-target" : "depth-stencil") + " view of " +
                            name + " with format " + std::string(toString(texture.format)));
    if (!(texture.bind & needed))
        return out.fail(ValidationError::TextureBindMissing, name + " was not created with the bind flag this view needs");
    if (mipCount == 0) mipCount = texture.mipLevels - std::min(firstMip, texture.mipLevels);
    if (firstMip >= texture.mipLevels || std::uint64_t(firstMip) + mipCount > texture.mipLevels)
        return out.fail(ValidationError::ViewMipRange,
                        name + ": mip range outside its " + std::to_string(texture.mipLevels) + " levels");
    return true;
}

bool validateSamplerDesc(const SamplerDesc& desc, CValidation& out) {
    static_assert(std::size_t(Filter::Count) == 2 && std::size_t(MipFilter::Count) == 3,
                  "a Filter or MipFilter was added: check it here and in every backend");
    static_assert(std::size_t(AddressMode::Count) == 4, "an AddressMode was added: check it here and in every backend");
    const std::string name = describe(desc.label, "sampler");
    if (!inEnum(desc.minFilter) || !inEnum(desc.magFilter) || !inEnum(desc.mipFilter))
        return out.fail(ValidationError::SamplerFilter, name + " has an unknown filter");
    if (!inEnum(desc.addressU) || !inEnum(desc.addressV))
        return out.fail(ValidationError::SamplerAddress, name + " has an unknown address mode");
    return true;
}

bool validateProgramDesc(const ProgramDesc& desc, CValidation& out) {
    // No enum to guard: a program is its stage texts; slots are in the shaders themselves.
    const std::string name = describe(desc.label, "program");
    const bool graphics = !desc.vertexSource.empty() || !desc.fragmentSource.empty();
    if (!desc.computeSource.empty()) {
        if (graphics)
            return out.fail(ValidationError::ProgramStagesMixed,
                            name + " has a compute source and a vertex or fragment source (make two programs)");
        return true;
    }
    if (desc.vertexSource.empty() || desc.fragmentSource.empty())
        return out.fail(ValidationError::ProgramSourceMissing, name + " lacks a vertex or fragment source");
    return true;
}

bool validateComputePipelineDesc(const ComputePipelineDesc& desc, CValidation& out) {
    if (!desc.program.valid())
        return out.fail(ValidationError::PipelineProgramMissing, describe(desc.label, "compute pipeline") + " has no program");
    return true;
}

bool validatePipelineDesc(const PipelineDesc& desc, CValidation& out) {
    static_assert(std::size_t(VertexFormat::Count) == 21, "a VertexFormat was added: check it here and in every backend");
    static_assert(std::size_t(Topology::Count) == 4 && std::size_t(CullMode::Count) == 3 &&
                      std::size_t(CompareFunc::Count) == 8 && std::size_t(BlendFactor::Count) == 6 &&
                      std::size_t(Toggle::Count) == 3,
                  "a pipeline-state enumerator was added: check it here and in every backend");
    const std::string name = describe(desc.label, "pipeline");
    if (!desc.program.valid()) return out.fail(ValidationError::PipelineProgramMissing, name + " has no program");
    if (!inEnum(desc.topology) || !inEnum(desc.raster.cull) || !inEnum(desc.depth.compare) || !inEnum(desc.depth.test) ||
        !inEnum(desc.depth.write) || !inEnum(desc.blend.src) || !inEnum(desc.blend.dst))
        return out.fail(ValidationError::PipelineState, name + " has a state value outside its enum");
    std::uint32_t usedLocations = 0;
    for (const auto& a : desc.layout.attributes) {
        if (a.format == VertexFormat::None) continue;
        if (!inEnum(a.format) || a.buffer >= kMaxVertexBuffers || desc.layout.buffers[a.buffer].stride == 0 ||
            a.location >= 32 || a.offset + vertexFormatSize(a.format) > desc.layout.buffers[a.buffer].stride ||
            (usedLocations & (1u << a.location)))
            return out.fail(ValidationError::PipelineLayout,
                            name + ": attribute at location " + std::to_string(a.location) +
                                " has a bad format, buffer slot, offset or a duplicate location");
        usedLocations |= 1u << a.location;
    }
    return true;
}

bool validateViewport(const Viewport& viewport, CValidation& out) {
    if (viewport.minDepth < 0 || viewport.maxDepth > 1 || !(viewport.minDepth <= viewport.maxDepth))
        return out.fail(ValidationError::ViewportInvalid, "viewport depth range outside [0,1]");
    return true;
}

} // namespace rtgi::render
