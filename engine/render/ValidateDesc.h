#pragma once
// The checks a description must pass before any backend sees it, one function per kind
// of description and apart from the code that creates the resource.
//
// Each returns true for a usable description; otherwise it records one id in `out`
// (which also logs it) and returns false. CRenderDevice's create* functions call them
// first, and they can be called alone to test a description without a device:
//
//     CValidation v;
//     if (!validateTextureDesc({.width = 0, .height = 4}, DeviceLimits{}, v))
//         assert(v.last() == ValidationError::TextureSize);
//
// Each check that reads an enum holds a static_assert on that enum's size, so adding an
// enumerator fails the build here until the check (and every backend) is looked at.
#include <cstdint>
#include <string_view>

#include "render/Descriptions.h"
#include "render/IBackendDriver.h"
#include "render/Validation.h"

namespace rtgi::render {

bool validateBufferDesc(const BufferDesc& desc, CValidation& out);
bool validateTextureDesc(const TextureDesc& desc, const DeviceLimits& limits, CValidation& out);
// A view of `texture` (named `textureName` in messages); mipCount 0 means all levels
// from firstMip.
bool validateViewDesc(ViewKind kind, const TextureRecord& texture, std::string_view textureName,
                      std::uint32_t firstMip, std::uint32_t mipCount, CValidation& out);
bool validateSamplerDesc(const SamplerDesc& desc, CValidation& out);
bool validateProgramDesc(const ProgramDesc& desc, CValidation& out);
// The program's liveness is the device's to check; this looks at the description only.
bool validatePipelineDesc(const PipelineDesc& desc, CValidation& out);
bool validateComputePipelineDesc(const ComputePipelineDesc& desc, CValidation& out);
bool validateViewport(const Viewport& viewport, CValidation& out);

// The texture a valid description makes, with every zero default filled in (no native id).
TextureRecord describeTexture(const TextureDesc& desc);
// The bind flags a buffer description means (zero: Bind::Vertex).
std::uint32_t bufferBindFlags(const BufferDesc& desc);

} // namespace rtgi::render
