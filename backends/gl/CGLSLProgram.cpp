#include "gl/CGLSLProgram.h"

#include <algorithm>

namespace rtgi::gl {

namespace {

std::vector<std::string> fileNames(const std::string& name, const std::vector<std::string>& includes) {
    std::vector<std::string> files{name};
    files.insert(files.end(), includes.begin(), includes.end());
    return files;
}

} // namespace

CGLSLProgram::CGLSLProgram(const render::ProgramDesc& desc) {
    if (!desc.computeSource.empty()) {
        const std::string csName = desc.computeName.empty() ? desc.label + ".comp" : desc.computeName;
        CGLSLShader cs(GL_COMPUTE_SHADER, desc.computeSource, fileNames(csName, desc.computeIncludes));
        errors_ = cs.errors();
        if (cs.shader()) link({cs.shader()}, csName);
        return;
    }
    const std::string vsName = desc.vertexName.empty() ? desc.label + ".vert" : desc.vertexName;
    const std::string fsName = desc.fragmentName.empty() ? desc.label + ".frag" : desc.fragmentName;
    CGLSLShader vs(GL_VERTEX_SHADER, desc.vertexSource, fileNames(vsName, desc.vertexIncludes));
    CGLSLShader fs(GL_FRAGMENT_SHADER, desc.fragmentSource, fileNames(fsName, desc.fragmentIncludes));
    errors_ = vs.errors() + fs.errors();
    if (!vs.shader() || !fs.shader()) return;
    link({vs.shader(), fs.shader()}, vsName + " + " + fsName);
}

void CGLSLProgram::link(std::initializer_list<GLuint> shaders, const std::string& names) {
    GLuint p = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(p, s);
    glLinkProgram(p);
    for (GLuint s : shaders) glDetachShader(p, s);
    GLint ok = GL_FALSE;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(p, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(p, GLsizei(log.size()), nullptr, log.data());
        errors_ += names + ": link: " + log.c_str();
        glDeleteProgram(p);
        return;
    }
    program_ = p;
}

CGLSLProgram::~CGLSLProgram() {
    if (program_) glDeleteProgram(program_);
}

} // namespace rtgi::gl
