// The Vulkan backend's one mechanism for GL's GLSL (vulkan/VulkanShaderCompiler.h): the
// preamble and #line rewriting, slots shifted into one binding space per kind, and
// fragment inputs matched to vertex outputs by name. No device needed: shaderc alone.
#include <gtest/gtest.h>

#include <algorithm>

#include "vulkan/SpirvInterface.h"
#include "vulkan/VulkanShaderCompiler.h"

namespace rtgi::test {
namespace {
using namespace vulkan;

// The value of decoration `decoration` (30 Location, 33 Binding) of the variable named `name`.
std::optional<std::uint32_t> decorationOf(const std::vector<std::uint32_t>& w, const std::string& name,
                                          std::uint32_t decoration) {
    std::uint32_t id = 0;
    for (std::size_t i = 5; i < w.size(); i += w[i] >> 16) {
        if ((w[i] & 0xFFFF) == 5 && std::string(reinterpret_cast<const char*>(&w[i + 2])) == name) id = w[i + 1];
        if ((w[i] & 0xFFFF) == 71 && id && w[i + 1] == id && w[i + 2] == decoration) return w[i + 3];
        if ((w[i] >> 16) == 0) break;
    }
    return std::nullopt;
}

TEST(VulkanGlsl, PreambleFollowsVersionAndLinesNameTheirFiles) {
    const std::string out = toVulkanGlsl("#version 450 core\nvoid f();\n#line 1 1\nint g;\n#line 3 0\nvoid main() {}\n",
                                         "main.frag", {"inc.glsl"});
    EXPECT_EQ(out.find("#version 450 core\n"), 0u) << out;
    EXPECT_NE(out.find("#define gl_VertexID gl_VertexIndex"), std::string::npos) << out;
    EXPECT_NE(out.find("#line 2 \"main.frag\"\nvoid f();"), std::string::npos) << "numbering resumes after the preamble\n" << out;
    EXPECT_NE(out.find("#line 1 \"inc.glsl\"\nint g;"), std::string::npos) << out;
    EXPECT_NE(out.find("#line 3 \"main.frag\"\nvoid main"), std::string::npos) << out;
}

TEST(VulkanShaderCompiler, AnErrorInAnIncludedFileNamesThatFileAndLine) {
    VulkanShaderCompiler compiler;
    const SpirvModule m = compiler.compile(ShaderStage::Fragment,
                                           "#version 450 core\n#line 1 1\n\nfloat broken() { return undefinedThing; }\n"
                                           "#line 2 0\nout vec4 c;\nvoid main() { c = vec4(broken()); }\n",
                                           "top.frag", {"helpers.glsl"});
    EXPECT_TRUE(m.words.empty());
    EXPECT_NE(m.errors.find("helpers.glsl:2:"), std::string::npos) << m.errors;
    EXPECT_NE(m.errors.find("undefinedThing"), std::string::npos) << m.errors;
}

TEST(VulkanShaderCompiler, EachSlotKindHasItsOwnBindingRange) {
    VulkanShaderCompiler compiler;
    const SpirvModule m = compiler.compile(ShaderStage::Fragment,
                                           "#version 450 core\n"
                                           "layout(std140, binding = 2) uniform Params { vec4 k; } params;\n"
                                           "layout(binding = 2) uniform sampler2D image;\n"
                                           "layout(std430, binding = 2) buffer Values { vec4 v[]; } values;\n"
                                           "out vec4 c;\n"
                                           "void main() { c = params.k + texture(image, vec2(0)) + values.v[0]; }\n",
                                           "slots.frag", {});
    ASSERT_FALSE(m.words.empty()) << m.errors;
    constexpr std::uint32_t kBinding = 33;
    EXPECT_EQ(decorationOf(m.words, "params", kBinding), kUniformBinding + 2);
    EXPECT_EQ(decorationOf(m.words, "image", kBinding), kTextureBinding + 2);
    EXPECT_EQ(decorationOf(m.words, "values", kBinding), kStorageBinding + 2);
}

TEST(SpirvInterface, FragmentInputsTakeTheLocationsOfTheVertexOutputsOfTheirNames) {
    VulkanShaderCompiler compiler;
    const SpirvModule vs = compiler.compile(ShaderStage::Vertex,
                                            "#version 450 core\nout vec2 first;\nout vec3 second;\nout float third;\n"
                                            "void main() { first = vec2(0); second = vec3(1); third = 2.0;"
                                            " gl_Position = vec4(0); }\n",
                                            "order.vert", {});
    SpirvModule fs = compiler.compile(ShaderStage::Fragment,
                                      "#version 450 core\nin float third;\nin vec2 first;\nout vec4 c;\n"
                                      "void main() { c = vec4(first, third, 1.0); }\n",
                                      "order.frag", {});
    ASSERT_FALSE(vs.words.empty()) << vs.errors;
    ASSERT_FALSE(fs.words.empty()) << fs.errors;
    constexpr std::uint32_t kLocation = 30;
    ASSERT_NE(decorationOf(fs.words, "third", kLocation), decorationOf(vs.words, "third", kLocation))
        << "shaderc numbers each stage alone, so the test would prove nothing";
    EXPECT_EQ(matchLocationsByName(vs.words, fs.words), "");
    EXPECT_EQ(decorationOf(fs.words, "third", kLocation), decorationOf(vs.words, "third", kLocation));
    EXPECT_EQ(decorationOf(fs.words, "first", kLocation), decorationOf(vs.words, "first", kLocation));
}

TEST(SpirvInterface, AnInputNoVertexOutputHasIsNamedInTheError) {
    VulkanShaderCompiler compiler;
    const SpirvModule vs = compiler.compile(ShaderStage::Vertex,
                                            "#version 450 core\nout vec2 uv;\nvoid main() { uv = vec2(0); gl_Position = vec4(0); }\n",
                                            "a.vert", {});
    SpirvModule fs = compiler.compile(ShaderStage::Fragment,
                                      "#version 450 core\nin vec2 texcoord;\nout vec4 c;\nvoid main() { c = vec4(texcoord, 0, 1); }\n",
                                      "a.frag", {});
    ASSERT_FALSE(vs.words.empty() || fs.words.empty()) << vs.errors << fs.errors;
    EXPECT_NE(matchLocationsByName(vs.words, fs.words).find("'texcoord'"), std::string::npos);
}

} // namespace
} // namespace rtgi::test
