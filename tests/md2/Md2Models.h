#pragma once
// The MD2 test models: the assimp test models (package assimp-testmodels), and a macro
// that skips the test without them.
#include <filesystem>
#include <optional>
#include <string>

#include "TestData.h"

namespace rtgi::test {

inline std::optional<std::filesystem::path> md2Model(const std::string& name) {
    return systemFile("/usr/share/assimp/models/MD2/" + name);
}

#define RTGI_REQUIRE_MD2_FILE(var, name)                                                   \
    auto var##_opt = ::rtgi::test::md2Model(name);                                         \
    if (!var##_opt) RTGI_SKIP_MISSING() << "assimp-testmodels absent: " << (name);          \
    const std::filesystem::path var = *var##_opt

} // namespace rtgi::test
