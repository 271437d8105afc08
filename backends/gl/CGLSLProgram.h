#pragma once
// A linked GLSL program and its slots (thesis 4.2.2: "provides communication between
// shaders and application").
//
// Uniforms travel in uniform blocks bound to numbered slots, and samplers to numbered
// texture units, the way Direct3D binds cbuffers and textures to registers. The shaders
// (GLSL 4.50) name those slots themselves with `layout(binding = N)`, so linking is all
// there is to do: nothing is looked up by name. Storage buffers likewise name their slots
// (`layout(std430, binding = N) buffer`). A compute program links its one stage alone.
#include <initializer_list>
#include <string>
#include <vector>

#include "gl/CGLSLShader.h"
#include "render/Descriptions.h"

namespace rtgi::gl {

class CGLSLProgram {
public:
    explicit CGLSLProgram(const render::ProgramDesc& desc);
    ~CGLSLProgram();
    CGLSLProgram(const CGLSLProgram&) = delete;
    CGLSLProgram& operator=(const CGLSLProgram&) = delete;

    GLuint program() const { return program_; }
    const std::string& errors() const { return errors_; }
    // Gives up ownership (the driver keeps the GL name in its tables).
    GLuint release() { GLuint p = program_; program_ = 0; return p; }

private:
    void link(std::initializer_list<GLuint> shaders, const std::string& names);

    GLuint program_ = 0;
    std::string errors_;
};

} // namespace rtgi::gl
