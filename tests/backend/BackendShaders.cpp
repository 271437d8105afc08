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

// The null backend compiles nothing; its text only has to be present, and says what a
// real backend's would do.
render::ProgramDesc nullSolidColor() {
    return {.vertexSource = "null: position from vertex slot 0",
            .fragmentSource = "null: colour from uniform slot " + std::to_string(kSolidColorBlock),
            .vertexName = "solid.vert",
            .fragmentName = "solid.frag",
            .label = "solid"};
}

struct Row {
    const char* backend;
    TestProgram program;
    render::ProgramDesc (*make)();
};

const Row kRows[] = {
    {"gl", TestProgram::SolidColor, glSolidColor},
    {"null", TestProgram::SolidColor, nullSolidColor},
};

} // namespace

render::ProgramDesc testProgram(const std::string& backend, TestProgram program) {
    for (const Row& r : kRows)
        if (r.backend == backend && r.program == program) return r.make();
    throw Error("tests/backend/BackendShaders.cpp",
                "no shader text for backend '" + backend + "', program " + std::to_string(int(program)));
}

} // namespace rtgi::test
