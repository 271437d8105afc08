#pragma once
// Where tests find their data and put their output.
//
// Scenes come from ../shared/scenes beside the checkout, or from $RTGI_SCENES. A test that
// needs something this machine lacks (a scene, a packaged model, a GL context, a display)
// stops with RTGI_SKIP_MISSING() << "what is missing": a skip on a developer's machine, a
// failure under RTGI_STRICT=1, which CI sets, so that missing data never reads as a pass.
// Only what CI lacks by design (a GPU: EGL's device platform) skips with a bare
// GTEST_SKIP() even then. A test never prints gtest's skip marker itself: ctest would mark
// it skipped whatever it asserted.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

#include "TestPaths.h"

namespace rtgi::test {

// RTGI_STRICT=1 (set by .ci/run): everything a test needs must be there.
inline bool strict() {
    const char* env = std::getenv("RTGI_STRICT");
    return env && *env && std::string(env) != "0";
}

inline std::filesystem::path scenesDir() {
    if (const char* env = std::getenv("RTGI_SCENES"); env && *env) return env;
    return defaultScenesDir();
}

// The path of a file under the scenes folder, or nothing when it is not there.
inline std::optional<std::filesystem::path> sceneFile(const std::string& relative) {
    auto p = scenesDir() / relative;
    if (std::filesystem::exists(p)) return p;
    return std::nullopt;
}

// A Debian-packaged model (assimp-testmodels, glmark2-data), or nothing.
inline std::optional<std::filesystem::path> systemFile(const std::string& absolute) {
    if (std::filesystem::exists(absolute)) return std::filesystem::path(absolute);
    return std::nullopt;
}

// A folder for a test's output (inputs it writes, failed-image diffs and such):
// <output>/<name>/<Suite.Test>. ctest runs every test as its own process, in parallel, so
// two tests that wrote into one folder would race (one read a file the other was still
// writing); the running test's own subfolder makes that impossible whatever `name` is.
inline std::filesystem::path outputDir(const std::string& name) {
    auto p = testOutputRoot() / name;
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        p /= std::string(info->test_suite_name()) + "." + info->name();
    std::filesystem::create_directories(p);
    return p;
}

} // namespace rtgi::test

// Ends the test for want of something this machine lacks; stream what it is:
//     if (!haveFonts) RTGI_SKIP_MISSING() << "fonts-dejavu-core not installed";
// Without RTGI_STRICT it is GTEST_SKIP(); with RTGI_STRICT=1 it is a fatal failure that
// names what is missing. (gtest's own GTEST_SKIP and GTEST_FAIL are this same statement
// with a fixed result type; here the type is chosen at run time.)
#define RTGI_SKIP_MISSING()                                                                 \
    return ::testing::internal::AssertHelper(                                               \
               ::rtgi::test::strict() ? ::testing::TestPartResult::kFatalFailure            \
                                      : ::testing::TestPartResult::kSkip,                   \
               __FILE__, __LINE__,                                                          \
               ::rtgi::test::strict() ? "RTGI_STRICT=1 and this test's requirement is missing" \
                                      : "skipped: requirement missing") = ::testing::Message()

#define RTGI_REQUIRE_SCENE(var, relative)                                                   \
    auto var##_opt = ::rtgi::test::sceneFile(relative);                                     \
    if (!var##_opt) RTGI_SKIP_MISSING() << "scene data absent: " << (::rtgi::test::scenesDir() / relative) \
                                        << " (set RTGI_SCENES)";                            \
    const std::filesystem::path var = *var##_opt
