#include "BenchPaths.h"

#include <cstdlib>

namespace rtgi::bench {

std::string scenesDir() {
    const char* env = std::getenv("RTGI_SCENES");
    return env && *env ? env : RTGI_DEFAULT_SCENES_DIR;
}

std::string convertPath() { return RTGI_CONVERT_PATH; }

} // namespace rtgi::bench
