#include "BackendShaders.h"

#include "core/Error.h"

namespace rtgi::test {
namespace {

// GLSL 4.50, slots from the constants above.
render::ProgramDesc glSolidColor() {
    const std::string block = std::to_string(kSolidColorBlock);
    return {.vertexSource = "#version 450 core\n"
                            "layout(location = 0) in vec2 position;\n"
                            "void main() { gl_Position = vec4(position, 0.0, 1.0); }\n",
            .fragmentSource = "#version 450 core\n"
                              "layout(std140, binding = " + block + ") uniform Params { vec4 color; };\n"
                              "out vec4 fragColor;\n"
                              "void main() { fragColor = color; }\n",
            .vertexName = "solid.vert",
            .fragmentName = "solid.frag",
            .label = "solid"};
}

std::string glSlot(std::uint32_t slot) { return std::to_string(slot); }

const char* kCoverTarget = "#version 450 core\n"
                           "void main() {\n"
                           "    vec2 p = vec2(gl_VertexID == 1 ? 3.0 : -1.0, gl_VertexID == 2 ? 3.0 : -1.0);\n"
                           "    gl_Position = vec4(p, 0.0, 1.0);\n"
                           "}\n";

render::ProgramDesc glDoubleEachValue() {
    return {.computeSource = "#version 450 core\n"
                             "layout(local_size_x = 64) in;\n"
                             "layout(std430, binding = " + glSlot(kValuesSlot) + ") buffer Values { uint values[]; };\n"
                             "void main() {\n"
                             "    uint i = gl_GlobalInvocationID.x;\n"
                             "    if (i < uint(values.length())) values[i] = values[i] * 2u + 1u;\n"
                             "}\n",
            .computeName = "double.comp",
            .label = "double"};
}

render::ProgramDesc glStoreColor() {
    return {.computeSource = "#version 450 core\n"
                             "layout(local_size_x = 1) in;\n"
                             "layout(std140, binding = " + glSlot(kSolidColorBlock) + ") uniform Params { vec4 color; };\n"
                             "layout(std430, binding = " + glSlot(kColorsSlot) + ") buffer Colors { vec4 colors[]; };\n"
                             "void main() { colors[0] = color; }\n",
            .computeName = "store_color.comp",
            .label = "store_color"};
}

// A graphics program whose vertex shader covers the target (kCoverTarget).
render::ProgramDesc glCoverTarget(std::string fragmentSource, std::string fragmentName) {
    std::string label = fragmentName.substr(0, fragmentName.find('.'));
    return {.vertexSource = kCoverTarget, .fragmentSource = std::move(fragmentSource), .vertexName = "cover.vert",
            .fragmentName = std::move(fragmentName), .label = std::move(label)};
}

render::ProgramDesc glColorFromStorage() {
    return glCoverTarget("#version 450 core\n"
                         "layout(std430, binding = " + glSlot(kColorsSlot) + ") readonly buffer Colors { vec4 colors[]; };\n"
                         "out vec4 fragColor;\n"
                         "void main() { fragColor = colors[0]; }\n",
                         "color_from_storage.frag");
}

render::ProgramDesc glCountFragments() {
    return glCoverTarget("#version 450 core\n"
                         "layout(std430, binding = " + glSlot(kValuesSlot) + ") buffer Values { uint count; };\n"
                         "out vec4 fragColor;\n"
                         "void main() { atomicAdd(count, 1u); fragColor = vec4(1.0); }\n",
                         "count_fragments.frag");
}

// The null backend compiles nothing; its text only has to be present, and says what a
// real backend's would do.
render::ProgramDesc nullSolidColor() {
    return {.vertexSource = "null: position from vertex slot 0",
            .fragmentSource = "null: colour from uniform slot " + std::to_string(kSolidColorBlock),
            .vertexName = "solid.vert",
            .fragmentName = "solid.frag",
            .label = "solid"};
}

render::ProgramDesc nullDoubleEachValue() {
    return {.computeSource = "null: values at storage slot " + std::to_string(kValuesSlot) + " doubled, plus one",
            .computeName = "double.comp", .label = "double"};
}

render::ProgramDesc nullStoreColor() {
    return {.computeSource = "null: uniform colour into storage slot " + std::to_string(kColorsSlot),
            .computeName = "store_color.comp", .label = "store_color"};
}

render::ProgramDesc nullColorFromStorage() {
    return {.vertexSource = "null: a triangle covering the target",
            .fragmentSource = "null: colour from storage slot " + std::to_string(kColorsSlot),
            .vertexName = "cover.vert", .fragmentName = "color_from_storage.frag", .label = "color_from_storage"};
}

render::ProgramDesc nullCountFragments() {
    return {.vertexSource = "null: a triangle covering the target",
            .fragmentSource = "null: one atomic add a fragment into storage slot " + std::to_string(kValuesSlot),
            .vertexName = "cover.vert", .fragmentName = "count_fragments.frag", .label = "count_fragments"};
}

struct Row {
    const char* backend;
    TestProgram program;
    render::ProgramDesc (*make)();
};

const Row kRows[] = {
    {"gl", TestProgram::SolidColor, glSolidColor},
    {"gl", TestProgram::DoubleEachValue, glDoubleEachValue},
    {"gl", TestProgram::StoreColor, glStoreColor},
    {"gl", TestProgram::ColorFromStorage, glColorFromStorage},
    {"gl", TestProgram::CountFragments, glCountFragments},
    // Vulkan compiles the GL text itself (vulkan/VulkanShaderCompiler.h): no shader twice.
    {"vulkan", TestProgram::SolidColor, glSolidColor},
    {"vulkan", TestProgram::DoubleEachValue, glDoubleEachValue},
    {"vulkan", TestProgram::StoreColor, glStoreColor},
    {"vulkan", TestProgram::ColorFromStorage, glColorFromStorage},
    {"vulkan", TestProgram::CountFragments, glCountFragments},
    {"null", TestProgram::SolidColor, nullSolidColor},
    {"null", TestProgram::DoubleEachValue, nullDoubleEachValue},
    {"null", TestProgram::StoreColor, nullStoreColor},
    {"null", TestProgram::ColorFromStorage, nullColorFromStorage},
    {"null", TestProgram::CountFragments, nullCountFragments},
};

} // namespace

render::ProgramDesc testProgram(const std::string& backend, TestProgram program) {
    for (const Row& r : kRows)
        if (r.backend == backend && r.program == program) return r.make();
    throw Error("tests/backend/BackendShaders.cpp",
                "no shader text for backend '" + backend + "', program " + std::to_string(int(program)));
}

} // namespace rtgi::test
