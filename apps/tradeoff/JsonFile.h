#pragma once
// A JSON file read whole, or an Error naming it: the tool's inputs (the views file, a
// baseline run) all start this way.
//
//     const nlohmann::json j = readJsonFile(path, "the views file");
//     // "views.json: cannot open the views file" or "views.json: not JSON: <parser's words>"
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/Error.h"

namespace rtgi::tradeoff {

inline nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what) {
    std::ifstream in(file);
    if (!in) throw Error(file.string(), "cannot open " + what);
    try {
        return nlohmann::json::parse(in);
    } catch (const std::exception& e) {
        throw Error(file.string(), std::string("not JSON: ") + e.what());
    }
}

} // namespace rtgi::tradeoff
