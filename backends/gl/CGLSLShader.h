#pragma once
// One compiled GLSL stage (thesis 4.2.2: "loading, compiling and deleting shaders").
//
// Compile errors come back as "file:line: message" lines, with the file name the caller
// gave (ssao.frag) rather than GL's source-string number, so an error points at the file
// to edit. Sources that were assembled from includes may carry `#line N K` directives;
// K indexes `fileNames` so each error names the included file it came from.
#include <string>
#include <vector>

#include "gl/GLApi.h"

namespace rtgi::gl {

class CGLSLShader {
public:
    // Compiles; on failure shader() is 0 and errors() holds the messages.
    CGLSLShader(GLenum stage, const std::string& source, std::vector<std::string> fileNames);
    ~CGLSLShader();
    CGLSLShader(const CGLSLShader&) = delete;
    CGLSLShader& operator=(const CGLSLShader&) = delete;

    GLuint shader() const { return shader_; }
    const std::string& errors() const { return errors_; }

    // Rewrites a driver's info log ("0:12(5): error: ..." on Mesa, "0(12) : error" on
    // NVIDIA) into "file:12: error: ...".
    static std::string mapInfoLog(const std::string& log, const std::vector<std::string>& fileNames);

private:
    GLuint shader_ = 0;
    std::string errors_;
};

} // namespace rtgi::gl
