#pragma once
// Matches a fragment shader's inputs to its vertex shader's outputs by name, as a GL program
// link does, for SPIR-V compiled one stage at a time.
//
// Vulkan matches stage interfaces by location only. The GL sources leave most varyings
// without a `layout(location = N)`, and shaderc numbers each stage's in declaration order,
// so a fragment shader that declares its inputs in another order than the vertex shader
// wrote them (or fewer of them) would read the wrong ones. This rewrites the Location
// decoration of every fragment input to that of the vertex output with the same name (an
// interface block's instance name, or its block name when the instance has none).
//
//     std::string error = matchLocationsByName(vertexWords, fragmentWords);   // fragmentWords patched
//
// The error names a fragment input no vertex output has, as GL's linker would refuse it.
#include <cstdint>
#include <string>
#include <vector>

namespace rtgi::vulkan {

std::string matchLocationsByName(const std::vector<std::uint32_t>& vertex, std::vector<std::uint32_t>& fragment);

} // namespace rtgi::vulkan
