#include "model/TexturePaths.h"

#include <algorithm>
#include <cctype>
#include <system_error>

#include "core/Log.h"
#include "model/C3DModel.h"

namespace rtgi {

namespace fs = std::filesystem;

namespace {

bool equalNoCase(const std::string& a, const std::string& b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
               return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
           });
}

bool isFile(const fs::path& p) {
    std::error_code ec;
    return fs::is_regular_file(p, ec);
}

// Walks the parts of `rel` below `base`, matching each case-insensitively.
fs::path matchParts(const fs::path& base, const fs::path& rel) {
    fs::path cur = base;
    for (const auto& part : rel) {
        std::string want = part.string();
        if (want.empty() || want == ".") continue;
        if (want == "..") { cur /= part; continue; }
        std::error_code ec;
        if (fs::exists(cur / part, ec)) { cur /= part; continue; }
        bool found = false;
        for (fs::directory_iterator it(cur, ec), end; !ec && it != end; it.increment(ec))
            if (equalNoCase(it->path().filename().string(), want)) {
                cur = it->path();
                found = true;
                break;
            }
        if (!found) return {};
    }
    return isFile(cur) ? cur : fs::path{};
}

} // namespace

fs::path resolveRelative(const fs::path& baseDir, const std::string& name) {
    if (name.empty()) return {};
    std::string n = name;
    std::replace(n.begin(), n.end(), '\\', '/');
    fs::path rel(n);
    if (rel.is_absolute()) {
        if (isFile(rel)) return rel;
        rel = rel.filename();
    }
    fs::path base = baseDir.empty() ? fs::path(".") : baseDir;
    if (isFile(base / rel)) return base / rel;
    if (auto p = matchParts(base, rel); !p.empty()) return p;
    if (rel.has_parent_path())
        if (auto p = matchParts(base, rel.filename()); !p.empty()) return p;
    return {};
}

void resolveTexturePaths(C3DModel& model, const fs::path& baseDir) {
    for (auto& t : model.textures) {
        t.path = resolveRelative(baseDir, t.name);
        if (t.path.empty()) logWarning(model.sourceName + ": texture '" + t.name + "' not found");
    }
}

} // namespace rtgi
