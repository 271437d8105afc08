#pragma once
// Where this build's tests, data and programs are. The paths are compiled into one
// translation unit (TestPaths.cpp) and nowhere else: every other test object is then the same
// whichever folder the tree was checked out or built in, so a second build of the tree (a
// fresh clone in CI, the mutation run's scratch copy) takes them from the compiler cache.
#include <filesystem>
#include <string>

namespace rtgi::test {

std::filesystem::path sourceDir();          // the checkout these tests were built from
std::filesystem::path defaultScenesDir();   // ../shared/scenes beside it ($RTGI_SCENES overrides: TestData.h)
std::filesystem::path testOutputRoot();     // <build>/test-output

// The programs the process tests run, as built in this build folder.
std::string demoPath();       // rtgi-demo
std::string convertPath();    // rtgi-convert
std::string tradeoffPath();   // rtgi-tradeoff

} // namespace rtgi::test
