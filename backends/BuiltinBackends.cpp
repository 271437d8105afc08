#include "BuiltinBackends.h"

#include "null/NullDriver.h"
#ifdef RTGI_HAVE_GL_BACKEND
#include "gl/GLBackend.h"
#endif
#ifdef RTGI_HAVE_VULKAN_BACKEND
#include "vulkan/VulkanBackend.h"
#endif

namespace rtgi {

// The table must name every enumerator: adding a backend means adding it here too.
static_assert(kBuiltinBackendNames.size() == std::size_t(BuiltinBackend::Count));

void registerBuiltinBackends() {
    null::registerNullBackend();
#ifdef RTGI_HAVE_GL_BACKEND
    gl::registerGLBackend();
#endif
#ifdef RTGI_HAVE_VULKAN_BACKEND
    vulkan::registerVulkanBackend();
#endif
}

} // namespace rtgi
