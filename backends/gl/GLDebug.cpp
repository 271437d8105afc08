#include "gl/GLDebug.h"

#include <string>

#include "core/Log.h"
#include "gl/GLApi.h"

namespace rtgi::gl {
namespace {

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                               const GLchar* message, const void*) {
    (void)source;
    std::string text = "GL debug (id " + std::to_string(id) + "): " +
                       std::string(message, length > 0 ? std::size_t(length) : std::char_traits<char>::length(message));
    if (type == GL_DEBUG_TYPE_ERROR) logError(text);
    else if (severity == GL_DEBUG_SEVERITY_HIGH) logWarning(text);
    else log(LogLevel::Debug, text);
}

} // namespace

bool installDebugMessages() {
    if (!GLEW_KHR_debug && !GLEW_VERSION_4_3) return false;
    glEnable(GL_DEBUG_OUTPUT);
    // Synchronous: the message arrives inside the call that caused it, so a log line
    // (or a debugger breakpoint) points at the right place.
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(onDebugMessage, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
    return true;
}

} // namespace rtgi::gl
