#include "TestPaths.h"

namespace rtgi::test {

std::filesystem::path sourceDir() { return RTGI_SOURCE_DIR; }
std::filesystem::path defaultScenesDir() { return RTGI_DEFAULT_SCENES_DIR; }
std::filesystem::path testOutputRoot() { return RTGI_TEST_OUTPUT_DIR; }
std::string demoPath() { return RTGI_DEMO_PATH; }
std::string convertPath() { return RTGI_CONVERT_PATH; }
std::string tradeoffPath() { return RTGI_TRADEOFF_PATH; }

} // namespace rtgi::test
