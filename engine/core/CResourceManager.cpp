#include "core/CResourceManager.h"

#include <cstdlib>
#include <fstream>
#include <system_error>

#include "core/Error.h"

namespace fs = std::filesystem;

namespace rtgi {
namespace {

std::string trim(std::string s) {
    const char* ws = " \t\r\n";
    s.erase(0, s.find_first_not_of(ws));
    s.erase(s.find_last_not_of(ws) + 1);
    return s;
}

std::optional<ResourceKind> kindFromName(std::string_view name) {
    for (int k = 0; k < int(ResourceKind::Count); ++k)
        if (toString(ResourceKind(k)) == name) return ResourceKind(k);
    return std::nullopt;
}

} // namespace

std::string_view toString(ResourceKind kind) {
    switch (kind) {
    case ResourceKind::Texture: return "textures";
    case ResourceKind::Model: return "models";
    case ResourceKind::Shader: return "shaders";
    case ResourceKind::Font: return "fonts";
    default: return "?";
    }
}

fs::path CResourceManager::installDataDir() {
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (ec) return {};
    return exe.parent_path().parent_path() / "share" / "rtgi";
}

fs::path CResourceManager::sourceTree() {
#ifdef RTGI_SOURCE_TREE
    // RTGI_NO_SOURCE_TREE=1 hides it, so a test can prove an installed copy stands alone.
    const char* off = std::getenv("RTGI_NO_SOURCE_TREE");
    if (off && *off && std::string_view(off) != "0") return {};
    return fs::path(RTGI_SOURCE_TREE);
#else
    return {};
#endif
}

CResourceManager::CResourceManager() {
    const fs::path installed = installDataDir();
    const fs::path source = sourceTree();
    for (int k = 0; k < int(ResourceKind::Count); ++k) {
        auto kind = ResourceKind(k);
        if (!installed.empty()) folders_[k].push_back(installed / toString(kind));
        // Running from a build tree: the sources are the data.
        if (!source.empty()) folders_[k].push_back(source / toString(kind));
    }
    folders_[int(ResourceKind::Font)].push_back("/usr/share/fonts/truetype/dejavu");
}

void CResourceManager::addFolder(ResourceKind kind, const fs::path& folder) {
    auto& list = folders_[int(kind)];
    list.insert(list.begin(), folder);
}

void CResourceManager::load(const fs::path& file) {
    std::ifstream in(file);
    if (!in) throw Error(file.string(), "cannot open resource file");
    const fs::path base = file.parent_path();
    std::string line;
    std::vector<std::pair<ResourceKind, fs::path>> parsed;
    for (std::uint64_t n = 1; std::getline(in, line); ++n) {
        line = trim(line.substr(0, line.find('#')));
        if (line.empty()) continue;
        auto eq = line.find('=');
        if (eq == std::string::npos) throw Error(whereLine(file.string(), n), "expected 'kind = folder'");
        std::string name = trim(line.substr(0, eq)), folder = trim(line.substr(eq + 1));
        auto kind = kindFromName(name);
        if (!kind) throw Error(whereLine(file.string(), n), "unknown resource kind '" + name +
                                                                 "' (textures, models, shaders, fonts)");
        if (folder.empty()) throw Error(whereLine(file.string(), n), "empty folder for '" + name + "'");
        fs::path p = folder;
        parsed.emplace_back(*kind, p.is_absolute() ? p : base / p);
    }
    // Later lines of the file are searched after earlier ones, all before the defaults.
    for (auto it = parsed.rbegin(); it != parsed.rend(); ++it) addFolder(it->first, it->second);
}

std::optional<fs::path> CResourceManager::find(ResourceKind kind, const fs::path& name) const {
    std::error_code ec;
    if (name.is_absolute()) return fs::exists(name, ec) ? std::optional(name) : std::nullopt;
    for (const auto& folder : folders_[int(kind)])
        if (fs::exists(folder / name, ec)) return folder / name;
    return std::nullopt;
}

fs::path CResourceManager::resolve(ResourceKind kind, const fs::path& name) const {
    if (auto p = find(kind, name)) return *p;
    std::string searched;
    for (const auto& f : folders_[int(kind)]) searched += "\n  " + f.string();
    throw Error(name.string(), "no such " + std::string(toString(kind)) + " resource; searched:" + searched);
}

std::vector<fs::path> CResourceManager::folders(ResourceKind kind) const { return folders_[int(kind)]; }

} // namespace rtgi
