#pragma once
// Where resources live (thesis 4.2.2: "determines absolute locations of each resource
// type from resource file").
//
// A resource file maps kinds to folders, one per line, relative to the file itself:
//
//     # rtgi resources
//     shaders  = ../shaders
//     textures = textures
//     models   = ../../shared/scenes
//     fonts    = /usr/share/fonts/truetype/dejavu
//
// A kind may be listed more than once; folders are searched in order, then the defaults:
// the install prefix (<exe>/../share/rtgi/<kind>) and, for a build tree, the source tree
// (unless RTGI_NO_SOURCE_TREE=1).
//
//     CResourceManager res;
//     res.load("data/resources.txt");               // optional
//     auto path = res.resolve(ResourceKind::Shader, "ssao.frag");   // throws if absent
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rtgi {

enum class ResourceKind { Texture, Model, Shader, Font, Count };

std::string_view toString(ResourceKind kind);   // "textures", "models", "shaders", "fonts"

class CResourceManager {
public:
    CResourceManager();   // with the default folders only

    // Reads a resource file; throws rtgi::Error with file and line on a bad line.
    void load(const std::filesystem::path& resourceFile);
    void addFolder(ResourceKind kind, const std::filesystem::path& folder);   // searched before defaults

    // The first existing file of that name; absolute names are returned as they are.
    std::optional<std::filesystem::path> find(ResourceKind kind, const std::filesystem::path& name) const;
    // As find(), but throws rtgi::Error listing the folders searched.
    std::filesystem::path resolve(ResourceKind kind, const std::filesystem::path& name) const;
    std::vector<std::filesystem::path> folders(ResourceKind kind) const;

    // The folder holding this executable's data: <prefix>/share/rtgi when installed.
    static std::filesystem::path installDataDir();
    // The source tree a build-tree executable falls back to; empty when there is none or
    // the environment sets RTGI_NO_SOURCE_TREE=1 (tests of an installed copy do).
    static std::filesystem::path sourceTree();

private:
    std::vector<std::filesystem::path> folders_[std::size_t(ResourceKind::Count)];
};

} // namespace rtgi
