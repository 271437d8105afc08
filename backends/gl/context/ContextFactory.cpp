// Picks a provider by name.
#include "gl/context/GLContextProvider.h"
#include "gl/context/Providers.h"

#include "core/Error.h"

namespace rtgi::gl {

std::vector<std::string> availableProviders() { return {"egl", "osmesa", "glfw"}; }

std::unique_ptr<IGLContext> createContext(const ContextOptions& options) {
    if (options.majorVersion > 0 && options.majorVersion * 10 + options.minorVersion < 45)
        throw Error(options.provider, "OpenGL " + std::to_string(options.majorVersion) + "." +
                                          std::to_string(options.minorVersion) +
                                          " requested; rtgi needs 4.5 core or newer");
    if (options.provider == "egl") return detail::createEglContext(options);
    if (options.provider == "osmesa") return detail::createOsmesaContext(options);
    if (options.provider == "glfw") return detail::createGlfwContext(options);
    std::string list;
    for (const auto& p : availableProviders()) list += (list.empty() ? "" : ", ") + p;
    throw Error(options.provider.empty() ? std::string("(empty)") : options.provider,
                "unknown GL context provider; available: " + list);
}

} // namespace rtgi::gl
