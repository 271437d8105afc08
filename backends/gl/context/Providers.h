#pragma once
// The providers' constructors, for ContextFactory.cpp only. Each creates its context,
// makes it current, and throws rtgi::Error naming itself and the reason on failure.
#include "gl/context/GLContextProvider.h"

namespace rtgi::gl::detail {

std::unique_ptr<IGLContext> createEglContext(const ContextOptions& options);
std::unique_ptr<IGLContext> createOsmesaContext(const ContextOptions& options);
std::unique_ptr<IGLContext> createGlfwContext(const ContextOptions& options);

// The GL versions to try, best first: the one asked for, or 4.5 (the shaders are GLSL 4.50).
struct GLVersion { int major, minor; };
inline std::vector<GLVersion> versionsToTry(const ContextOptions& o) {
    if (o.majorVersion > 0) return {{o.majorVersion, o.minorVersion}};
    return {{4, 5}};
}
inline std::string versionList(const std::vector<GLVersion>& v) {
    std::string s;
    for (const auto& x : v) s += (s.empty() ? "" : ", ") + std::to_string(x.major) + "." + std::to_string(x.minor);
    return s;
}
inline int widthOr(const ContextOptions& o) { return o.width > 0 ? o.width : 640; }
inline int heightOr(const ContextOptions& o) { return o.height > 0 ? o.height : 480; }

} // namespace rtgi::gl::detail
