#include "BuiltinBackends.h"

#include "null/NullDriver.h"
#ifdef RTGI_HAVE_GL_BACKEND
#include "gl/GLBackend.h"
#endif

namespace rtgi {

// The table must name every enumerator: adding a backend means adding it here too.
static_assert(kBuiltinBackendNames.size() == std::size_t(BuiltinBackend::Count));

void registerBuiltinBackends() {
    null::registerNullBackend();
#ifdef RTGI_HAVE_GL_BACKEND
    gl::registerGLBackend();
#endif
}

} // namespace rtgi
