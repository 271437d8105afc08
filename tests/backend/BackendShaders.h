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
    // Compute, 64 invocations a group: every uint of the storage buffer at kValuesSlot
    // becomes 2 * value + 1 (the buffer's length is the array's).
    DoubleEachValue,
    // Compute, one invocation: writes the uniform block's vec4 at kSolidColorBlock into
    // element 0 of the vec4 array in the storage buffer at kColorsSlot.
    StoreColor,
    // Graphics: a triangle covering the target, made in the vertex shader (no vertex
    // buffer); fills with element 0 of the vec4 array at kColorsSlot.
    ColorFromStorage,
    // Graphics, the same triangle: each fragment adds 1 to the uint at kValuesSlot
    // (atomically) and writes white.
    CountFragments,
};

inline constexpr std::uint32_t kSolidColorBlock = 0;
inline constexpr std::uint32_t kValuesSlot = 0;
inline constexpr std::uint32_t kColorsSlot = 1;

render::ProgramDesc testProgram(const std::string& backend, TestProgram program);

} // namespace rtgi::test
