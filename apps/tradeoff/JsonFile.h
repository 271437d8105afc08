#pragma once
// A JSON file read whole, or an Error naming it: the tool's inputs (the views file, a
// baseline run) all start this way.
//
//     const nlohmann::json j = readJsonFile(path, "the views file");
//     // "views.json: cannot open the views file", "views.json: not JSON: <parser's words>",
//     // or, for a file larger than any the tool writes, "views.json: 300000000 bytes, ..."
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/Error.h"

namespace rtgi::tradeoff {

// A full run's tradeoff.json is about 2 MB; the limit keeps a wrong file from being read whole.
constexpr std::uintmax_t kMaxJsonFileBytes = 256u << 20;

inline nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what,
                                   std::uintmax_t maxBytes = kMaxJsonFileBytes) {
    std::ifstream in(file);
    if (!in) throw Error(file.string(), "cannot open " + what);
    std::error_code ec;
    if (const std::uintmax_t size = std::filesystem::file_size(file, ec); !ec && size > maxBytes)
        throw Error(file.string(), std::to_string(size) + " bytes, more than the " + std::to_string(maxBytes) + " " + what + " may have");
    try {
        return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw Error(file.string(), std::string("not JSON: ") + e.what());
    }
}

} // namespace rtgi::tradeoff
