// Fills GLEW's function pointers and our GL 1.1 redirections from a context's loader.
#include "gl/GLApi.h"

#include "core/Error.h"
#include "gl/context/GLContextProvider.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace rtgi::gl {

namespace {

// Function pointers of any type have one size and representation on the platforms we
// build for; copying the bytes is how a generic loader stores into a typed pointer.
static_assert(sizeof(GLProc) == sizeof(void (*)(GLenum)));

std::string str(GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? reinterpret_cast<const char*>(s) : "";
}

// GL_MAJOR_VERSION exists from GL 3.0; older contexts only have the string.
void queryVersion(int& major, int& minor) {
    major = minor = 0;
    while (glGetError() != GL_NO_ERROR) {}
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (glGetError() != GL_NO_ERROR || major == 0) {
        major = minor = 0;
        std::sscanf(str(GL_VERSION).c_str(), "%d.%d", &major, &minor);
    }
}

} // namespace

int loadFunctions(const IGLContext& context) {
    const std::string provider = context.providerName();
    int loaded = 0;
    std::vector<const char*> missing;
    for (std::size_t i = 0; i < detail::kFunctionCount; ++i) {
        const detail::FunctionSlot& slot = detail::kFunctions[i];
        GLProc proc = context.getProcAddress(slot.name);
        std::memcpy(slot.address, &proc, sizeof proc);
        if (proc) ++loaded;
        else if (slot.required) missing.push_back(slot.name);
    }
    if (!rtgi_gl11_glGetString || !rtgi_gl11_glGetIntegerv || !rtgi_gl11_glGetError)
        throw Error(provider, "the context's loader gives no glGetString/glGetIntegerv/glGetError");

    int major = 0, minor = 0;
    queryVersion(major, minor);
    if (major * 10 + minor < 45)
        throw Error(provider, "OpenGL " + std::to_string(major) + "." + std::to_string(minor) +
                                  " context (\"" + str(GL_VERSION) + "\", " + str(GL_RENDERER) +
                                  "); rtgi needs OpenGL 4.5 core or newer (its shaders are GLSL 4.50)");
    if (!missing.empty()) {
        std::string list;
        for (std::size_t i = 0; i < missing.size() && i < 8; ++i)
            list += (i ? ", " : "") + std::string(missing[i]);
        if (missing.size() > 8) list += ", ...";
        throw Error(provider, std::to_string(missing.size()) +
                                  " functions that OpenGL 3.3 core requires are missing: " + list);
    }

    // GLEW's flags: GL_VERSION_x_y up to the context's version, extensions as listed.
    std::unordered_map<std::string_view, GLboolean*> flags;
    flags.reserve(detail::kFlagCount);
    for (std::size_t i = 0; i < detail::kFlagCount; ++i) {
        const detail::FlagSlot& f = detail::kFlags[i];
        *f.flag = GL_FALSE;
        flags.emplace(f.name, f.flag);
        int fmaj = 0, fmin = 0;
        if (std::sscanf(f.name, "GL_VERSION_%d_%d", &fmaj, &fmin) == 2 &&
            fmaj * 10 + fmin <= major * 10 + minor)
            *f.flag = GL_TRUE;
    }
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
        if (!e) continue;
        auto it = flags.find(reinterpret_cast<const char*>(e));
        if (it != flags.end()) *it->second = GL_TRUE;
    }
    while (glGetError() != GL_NO_ERROR) {}
    return loaded;
}

ContextInfo contextInfo() {
    ContextInfo info;
    info.version = str(GL_VERSION);
    info.renderer = str(GL_RENDERER);
    info.vendor = str(GL_VENDOR);
    info.glslVersion = str(GL_SHADING_LANGUAGE_VERSION);
    queryVersion(info.major, info.minor);
    GLint mask = 0, flags = 0;
    if (info.major * 10 + info.minor >= 32) glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &mask);
    if (info.major >= 3) glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
    info.coreProfile = (mask & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
    info.debugContext = (flags & GL_CONTEXT_FLAG_DEBUG_BIT) != 0;
    while (glGetError() != GL_NO_ERROR) {}
    return info;
}

bool hasExtension(const char* name) {
    GLint count = 0;
    glGetIntegerv(GL_NUM_EXTENSIONS, &count);
    for (GLint i = 0; i < count; ++i) {
        const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
        if (e && std::strcmp(reinterpret_cast<const char*>(e), name) == 0) return true;
    }
    return false;
}

} // namespace rtgi::gl
