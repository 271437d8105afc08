#include "vulkan/VulkanShaderCompiler.h"

#include <shaderc/shaderc.h>

#include <sstream>

namespace rtgi::vulkan {
namespace {

// Vulkan's GLSL names for what the GL sources use; see the header for why they agree.
constexpr const char* kPreamble = "#extension GL_GOOGLE_cpp_style_line_directive : require\n"
                                  "#define RTGI_VULKAN 1\n"
                                  "#define gl_VertexID gl_VertexIndex\n"
                                  "#define gl_InstanceID gl_InstanceIndex\n";

std::string quoted(const std::string& name) { return "\"" + name + "\""; }

// "#line N K" -> "#line N \"file\"": the name of source number K.
bool rewriteLine(const std::string& trimmed, const std::string& name, const std::vector<std::string>& includes,
                 std::string& out) {
    std::istringstream in(trimmed.substr(5));
    long line = 0, source = -1;
    if (!(in >> line)) return false;
    if (!(in >> source)) return false;   // "#line N" alone keeps the current file
    const std::string& file = source == 0 ? name
                              : source > 0 && std::size_t(source) <= includes.size() ? includes[std::size_t(source) - 1]
                                                                                      : name;
    out += "#line " + std::to_string(line) + " " + quoted(file) + "\n";
    return true;
}

shaderc_shader_kind kindOf(ShaderStage s) {
    switch (s) {
    case ShaderStage::Vertex: return shaderc_glsl_vertex_shader;
    case ShaderStage::Fragment: return shaderc_glsl_fragment_shader;
    case ShaderStage::Compute: return shaderc_glsl_compute_shader;
    }
    return shaderc_glsl_vertex_shader;
}

} // namespace

std::string toVulkanGlsl(const std::string& source, const std::string& name, const std::vector<std::string>& includes) {
    std::istringstream in(source);
    std::string line, out;
    bool preambleDone = false;
    for (int n = 1; std::getline(in, line); ++n) {
        const std::string trimmed = line.substr(std::min(line.find_first_not_of(" \t"), line.size()));
        if (trimmed.rfind("#line", 0) == 0 && rewriteLine(trimmed, name, includes, out)) continue;
        out += line + "\n";
        if (!preambleDone && trimmed.rfind("#version", 0) == 0) {
            out += kPreamble;
            out += "#line " + std::to_string(n + 1) + " " + quoted(name) + "\n";
            preambleDone = true;
        }
    }
    return out;
}

struct VulkanShaderCompiler::Impl {
    shaderc_compiler_t compiler = shaderc_compiler_initialize();
    shaderc_compile_options_t options = shaderc_compile_options_initialize();

    Impl() {
        shaderc_compile_options_set_source_language(options, shaderc_source_language_glsl);
        shaderc_compile_options_set_target_env(options, shaderc_target_env_vulkan, shaderc_env_version_vulkan_1_3);
        // The driver (lavapipe's NIR, a GPU's compiler) optimises anyway; spirv-opt would
        // only add to every program's creation time.
        shaderc_compile_options_set_optimization_level(options, shaderc_optimization_level_zero);
        shaderc_compile_options_set_auto_map_locations(options, true);
        shaderc_compile_options_set_binding_base(options, shaderc_uniform_kind_buffer, kUniformBinding);
        shaderc_compile_options_set_binding_base(options, shaderc_uniform_kind_texture, kTextureBinding);
        shaderc_compile_options_set_binding_base(options, shaderc_uniform_kind_storage_buffer, kStorageBinding);
    }
    ~Impl() {
        shaderc_compile_options_release(options);
        shaderc_compiler_release(compiler);
    }
};

VulkanShaderCompiler::VulkanShaderCompiler() : impl_(std::make_unique<Impl>()) {}
VulkanShaderCompiler::~VulkanShaderCompiler() = default;

SpirvModule VulkanShaderCompiler::compile(ShaderStage stage, const std::string& source, const std::string& name,
                                          const std::vector<std::string>& includes) {
    const std::string text = toVulkanGlsl(source, name, includes);
    auto key = std::make_pair(int(stage), text);
    if (auto it = cache_.find(key); it != cache_.end()) return {it->second, {}};

    shaderc_compilation_result_t result = shaderc_compile_into_spv(
        impl_->compiler, text.data(), text.size(), kindOf(stage), name.empty() ? "shader" : name.c_str(), "main",
        impl_->options);
    SpirvModule module;
    if (shaderc_result_get_compilation_status(result) == shaderc_compilation_status_success) {
        const auto* words = reinterpret_cast<const std::uint32_t*>(shaderc_result_get_bytes(result));
        module.words.assign(words, words + shaderc_result_get_length(result) / 4);
        cache_.emplace(std::move(key), module.words);
    } else {
        // shaderc already writes "file:line: error: message"; only its summary line goes.
        std::istringstream in(shaderc_result_get_error_message(result));
        for (std::string line; std::getline(in, line);)
            if (!line.empty() && line.find(" generated.") == std::string::npos) module.errors += line + "\n";
        if (module.errors.empty()) module.errors = (name.empty() ? std::string("shader") : name) + ": compilation failed\n";
    }
    shaderc_result_release(result);
    return module;
}

} // namespace rtgi::vulkan
