#pragma once
// GLSL sources read from the shader folders, with `#include "file.glsl"` resolved.
//
// Each included file's lines are marked with `#line N K` so the backend's compile errors
// name the included file and its line, not a line of the assembled text. Includes are
// resolved relative to the including file first, then along the shader search path; a
// cycle or a depth above 16 is an error naming the chain.
//
//     CResourceManager res;
//     ProgramDesc desc = loadProgramSources(res, "forward.vert", "forward.frag");
//     auto program = device.createProgram(desc);   // slots: layout(binding = N) in the text
#include <filesystem>
#include <string>
#include <vector>

#include "core/CResourceManager.h"
#include "render/Descriptions.h"

namespace rtgi::render {

struct CShaderSource {
    std::string text;
    std::string name;                    // the main file's name ("forward.frag")
    std::vector<std::string> includes;   // names for #line source numbers 1, 2, ...
};

// Throws rtgi::Error naming the file (and line of a bad #include).
CShaderSource loadShaderSource(const CResourceManager& resources, const std::string& name,
                               const std::string& defines = {});
// Both stages; `defines` ("#define SAMPLES 16\n") go right after each #version line.
ProgramDesc loadProgramSources(const CResourceManager& resources, const std::string& vertex,
                               const std::string& fragment, const std::string& defines = {});
// A compute program (ProgramDesc::computeSource) from one file, defines as above.
ProgramDesc loadComputeSource(const CResourceManager& resources, const std::string& compute,
                              const std::string& defines = {});

} // namespace rtgi::render
