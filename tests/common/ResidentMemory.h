#pragma once
// This process's resident memory (VmRSS in /proc/self/status), for tests that bound how
// much a long run may grow. Linux only, as the tests that use it are.
#include <cstddef>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

namespace rtgi::test {

// Resident bytes now, or nothing where /proc/self/status has no VmRSS line.
inline std::optional<std::size_t> residentBytes() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        if (line.rfind("VmRSS:", 0) != 0) continue;
        std::istringstream fields(line.substr(6));
        std::size_t kib = 0;
        std::string unit;
        if (fields >> kib >> unit && unit == "kB") return kib * 1024;
        return std::nullopt;
    }
    return std::nullopt;
}

} // namespace rtgi::test
