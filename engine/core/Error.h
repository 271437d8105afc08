#pragma once
// The one exception type for bad input and failed operations.
//
// A message always says where: the file, and the place in it (byte offset for binary
// formats, line for text formats, JSON path for scene files), then what is wrong.
// Tools print what() and exit non-zero; nothing is half-done when it is thrown.
//
//     throw rtgi::Error(rtgi::where(path, byteOffset), "face count 70000 exceeds chunk");
//     // -> "models/a.3ds: byte 1234: face count 70000 exceeds chunk"
#include <cstdint>
#include <stdexcept>
#include <string>

namespace rtgi {

class Error : public std::runtime_error {
public:
    Error(const std::string& where, const std::string& what)
        : std::runtime_error(where.empty() ? what : where + ": " + what) {}
    explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// "file: byte N" — for binary formats.
inline std::string where(const std::string& file, std::uint64_t byteOffset) {
    return file + ": byte " + std::to_string(byteOffset);
}
// "file: line N" — for text formats.
inline std::string whereLine(const std::string& file, std::uint64_t line) {
    return file + ": line " + std::to_string(line);
}

} // namespace rtgi
