#pragma once
// The programs the conformance tests draw with, each written once per backend in that
// backend's own shading language. A test names the program; the fixture gives the text
// of the backend under test, so the tests themselves hold no shader source and run
// unchanged on every backend:
//
//     auto program = dev().createProgram(programDesc(TestProgram::SolidColor));
//
// A backend added to BuiltinBackends needs its row here; without one the fixture throws,
// naming the backend and the program.
#include <cstdint>
#include <string>

#include "render/Descriptions.h"

namespace rtgi::test {

enum class TestProgram {
    // Vertex slot 0: Float2 clip-space positions. Fills with the colour in the uniform
    // block at kSolidColorBlock (one vec4, std140).
    SolidColor,
};

inline constexpr std::uint32_t kSolidColorBlock = 0;

render::ProgramDesc testProgram(const std::string& backend, TestProgram program);

} // namespace rtgi::test
