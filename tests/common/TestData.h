#pragma once
// Where tests find their data and put their output.
//
// Scenes come from ../shared/scenes beside the checkout, or from $RTGI_SCENES. A test
// that needs a scene that is absent calls GTEST_SKIP() with the reason, never passes.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>

namespace rtgi::test {

inline std::filesystem::path sourceDir() { return RTGI_SOURCE_DIR; }

inline std::filesystem::path scenesDir() {
    if (const char* env = std::getenv("RTGI_SCENES"); env && *env) return env;
    return RTGI_DEFAULT_SCENES_DIR;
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
    auto p = std::filesystem::path(RTGI_TEST_OUTPUT_DIR) / name;
    if (const auto* info = ::testing::UnitTest::GetInstance()->current_test_info())
        p /= std::string(info->test_suite_name()) + "." + info->name();
    std::filesystem::create_directories(p);
    return p;
}

} // namespace rtgi::test

#define RTGI_REQUIRE_SCENE(var, relative)                                                   \
    auto var##_opt = ::rtgi::test::sceneFile(relative);                                     \
    if (!var##_opt) GTEST_SKIP() << "scene data absent: " << (::rtgi::test::scenesDir() / relative) \
                                 << " (set RTGI_SCENES)";                                   \
    const std::filesystem::path var = *var##_opt
