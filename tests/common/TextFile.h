#pragma once
// A whole file as a string (bytes as they are; empty when it cannot be read: the test that
// reads it then fails on the content, naming the file).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace rtgi::test {

inline std::string readTextFile(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

} // namespace rtgi::test
