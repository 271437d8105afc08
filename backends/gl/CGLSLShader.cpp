#include "gl/CGLSLShader.h"

#include <regex>
#include <sstream>

namespace rtgi::gl {

CGLSLShader::CGLSLShader(GLenum stage, const std::string& source, std::vector<std::string> fileNames) {
    GLuint s = glCreateShader(stage);
    const char* text = source.c_str();
    const GLint length = GLint(source.size());
    glShaderSource(s, 1, &text, &length);
    glCompileShader(s);
    GLint ok = GL_FALSE, logLength = 0;
    glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
    glGetShaderiv(s, GL_INFO_LOG_LENGTH, &logLength);
    if (!ok) {
        std::string log(std::size_t(std::max(logLength, 1)), '\0');
        glGetShaderInfoLog(s, GLsizei(log.size()), nullptr, log.data());
        log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
        if (fileNames.empty()) fileNames.push_back(stage == GL_VERTEX_SHADER ? "vertex shader" : "fragment shader");
        errors_ = mapInfoLog(log, fileNames);
        glDeleteShader(s);
        return;
    }
    shader_ = s;
}

CGLSLShader::~CGLSLShader() {
    if (shader_) glDeleteShader(shader_);
}

std::string CGLSLShader::mapInfoLog(const std::string& log, const std::vector<std::string>& fileNames) {
    // Mesa: "0:12(5): error: msg"; NVIDIA: "0(12) : error C0000: msg".
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(.*)$)");
    static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(.*)$)");
    std::istringstream in(log);
    std::string line, out;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::smatch m;
        std::string file, lineNo, message;
        if (std::regex_match(line, m, mesa)) {
            file = m[1];
            lineNo = m[2];
            message = m[4];
        } else if (std::regex_match(line, m, nvidia)) {
            file = m[1];
            lineNo = m[2];
            message = m[3];
        } else {
            out += line + "\n";
            continue;
        }
        std::size_t index = std::stoul(file);
        const std::string& name = index < fileNames.size() ? fileNames[index] : fileNames.front();
        out += name + ":" + lineNo + ": " + message + "\n";
    }
    return out;
}

} // namespace rtgi::gl
