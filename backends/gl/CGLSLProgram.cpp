#include "gl/CGLSLProgram.h"

namespace rtgi::gl {

CGLSLProgram::CGLSLProgram(const render::ProgramDesc& desc) {
    const std::string vsName = desc.vertexName.empty() ? desc.label + ".vert" : desc.vertexName;
    const std::string fsName = desc.fragmentName.empty() ? desc.label + ".frag" : desc.fragmentName;
    std::vector<std::string> vsFiles{vsName}, fsFiles{fsName};
    vsFiles.insert(vsFiles.end(), desc.vertexIncludes.begin(), desc.vertexIncludes.end());
    fsFiles.insert(fsFiles.end(), desc.fragmentIncludes.begin(), desc.fragmentIncludes.end());
    CGLSLShader vs(GL_VERTEX_SHADER, desc.vertexSource, vsFiles);
    CGLSLShader fs(GL_FRAGMENT_SHADER, desc.fragmentSource, fsFiles);
    errors_ = vs.errors() + fs.errors();
    if (!vs.shader() || !fs.shader()) return;

    GLuint p = glCreateProgram();
    glAttachShader(p, vs.shader());
    glAttachShader(p, fs.shader());
    glLinkProgram(p);
    glDetachShader(p, vs.shader());
    glDetachShader(p, fs.shader());
    GLint ok = GL_FALSE;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(p, GLsizei(log.size()), nullptr, log.data());
        errors_ += vsName + " + " + fsName + ": link: " + log.c_str();
        glDeleteProgram(p);
        return;
    }
    program_ = p;
}

CGLSLProgram::~CGLSLProgram() {
    if (program_) glDeleteProgram(program_);
}

} // namespace rtgi::gl
