#pragma once
// The GL backend's GLSL 4.50, compiled to SPIR-V for Vulkan with shaderc at program creation.
// No shader exists twice: the sources in shaders/ (and every ProgramDesc) are the GL ones,
// and what Vulkan's GLSL wants differently is handled here, in one place, for all of them:
//
// - Bindings. Shaders write `layout(binding = N)` with N from shaders/include/slots.glsl,
//   counted per kind as D3D's registers are (uniform blocks, textures and storage buffers
//   each from 0). Vulkan has one binding space a descriptor set, so shaderc shifts each kind
//   into its own range of set 0: uniform block N is binding kUniformBinding + N, texture N
//   kTextureBinding + N, storage buffer N kStorageBinding + N (VulkanDriver's descriptor set
//   layout has exactly these).
// - gl_VertexID and gl_InstanceID are defined as Vulkan's gl_VertexIndex and gl_InstanceIndex
//   by a preamble after the #version line. They agree because the driver never passes a
//   first instance to Vulkan (it offsets per-instance vertex buffers instead, as GL 3.3 does).
// - Varyings without a location (GL matches them by name) get locations from shaderc's
//   automatic mapping, and SpirvInterface.h then gives each fragment input the location of
//   the vertex output of the same name.
// - Clip-space depth (GL's [-w, w]) and y (GL's up) are not touched in the shaders at all:
//   pipelines use VK_EXT_depth_clip_control's negative-one-to-one depth, and render with GL's
//   row order (see VulkanDriver.h), so the same vertex shader puts a vertex at the same pixel.
// - Errors name the file and line as GL's do ("ssao.frag:12: message"): the `#line N K`
//   directives CShaderSource writes are rewritten to `#line N "file"` before compiling.
//
// Compiled modules are kept in memory, keyed by the exact text and stage, so a program built
// again (a technique switched back, a test fixture) does not pay for shaderc twice.
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/Descriptions.h"

namespace rtgi::vulkan {

inline constexpr std::uint32_t kUniformBinding = 0;
inline constexpr std::uint32_t kTextureBinding = kUniformBinding + render::kMaxUniformSlots;
inline constexpr std::uint32_t kStorageBinding = kTextureBinding + render::kMaxTextureSlots;
inline constexpr std::uint32_t kBindingCount = kStorageBinding + render::kMaxStorageSlots;

enum class ShaderStage { Vertex, Fragment, Compute };

struct SpirvModule {
    std::vector<std::uint32_t> words;   // empty on failure
    std::string errors;                 // "file:line: message" lines
};

// `source` as a Vulkan GLSL compiler needs it: the preamble after #version and `#line N K`
// rewritten with file names (`name` for K = 0, includes[K - 1] for K >= 1).
std::string toVulkanGlsl(const std::string& source, const std::string& name, const std::vector<std::string>& includes);

class VulkanShaderCompiler {
public:
    VulkanShaderCompiler();
    ~VulkanShaderCompiler();
    VulkanShaderCompiler(const VulkanShaderCompiler&) = delete;
    VulkanShaderCompiler& operator=(const VulkanShaderCompiler&) = delete;

    SpirvModule compile(ShaderStage stage, const std::string& source, const std::string& name,
                        const std::vector<std::string>& includes);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::map<std::pair<int, std::string>, std::vector<std::uint32_t>> cache_;
};

} // namespace rtgi::vulkan
