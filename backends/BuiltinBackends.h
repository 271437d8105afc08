#pragma once
// Registers every backend compiled into this build ("null", "gl") in the table of
// render/BackendRegistry.h. Call once before createBackend(); calling again is harmless.
#include <array>
#include <string_view>

namespace rtgi {

// The backends this build knows, in the order tests iterate them.
enum class BuiltinBackend { Null, GL, Count };
inline constexpr std::array<std::string_view, std::size_t(BuiltinBackend::Count)> kBuiltinBackendNames = {"null", "gl"};

void registerBuiltinBackends();

} // namespace rtgi
