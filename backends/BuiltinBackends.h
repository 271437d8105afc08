#pragma once
// Registers every backend compiled into this build ("null", "gl", and "vulkan" where the
// Vulkan loader and shaderc were found at configure time) in the table of
// render/BackendRegistry.h. Call once before createBackend(); calling again is harmless.
#include <array>
#include <string_view>

namespace rtgi {

// The backends this project knows, in the order tests iterate them. A build without the
// Vulkan SDK packages registers no "vulkan" row; createBackend("vulkan") then throws,
// naming the backends that are registered.
enum class BuiltinBackend { Null, GL, Vulkan, Count };
inline constexpr std::array<std::string_view, std::size_t(BuiltinBackend::Count)> kBuiltinBackendNames = {"null", "gl",
                                                                                                         "vulkan"};

void registerBuiltinBackends();

} // namespace rtgi
