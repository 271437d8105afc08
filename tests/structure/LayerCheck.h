#pragma once
// The include check: layers point one way (design.md: apps -> engine -> render interface <-
// backends), and a layer may include only the layers it links.
//
// What a layer is comes from the build, not from a list (cmake/Layers.cmake writes it): each
// folder under engine/ and backends/ that defines library targets is a layer, its files are
// those below it that no deeper layer holds, and what it may include is itself and every
// layer its targets link, directly or through others. So a new folder is checked from the day
// it gains a library, and a folder with sources but no library is itself an error.
//
// Includes are read as the preprocessor reads them: "#", optional blanks, "include", then a
// "quoted" or <angled> name, however indented; a quoted name is looked up beside the file
// first, then on the include path the layer is compiled with, an angled one on that path
// alone. Whatever the spelling ("ao/x.h", <ao/x.h>, "../ao/x.h"), the file it finds decides.
//
//     const LayerMap map = LayerMap::read(build / "layers.tsv");
//     const LayerReport report = checkLayers(map, sourceRoot);
//     for (const std::string& v : report.violations) std::puts(v.c_str());
#include <cstddef>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

namespace rtgi::test {

struct Layer {
    std::filesystem::path folder;                  // absolute, as the build names it
    std::vector<std::string> targets;              // the library targets defined there
    std::set<std::string> links;                   // what they link (targets of any kind)
    std::vector<std::filesystem::path> includePath;   // their include directories, in order
};

class LayerMap {
public:
    // The manifest of cmake/Layers.cmake; throws rtgi::Error naming the file and line.
    static LayerMap read(const std::filesystem::path& manifest);
    void add(const std::string& target, const std::filesystem::path& folder, const std::vector<std::string>& links,
             const std::vector<std::filesystem::path>& includePath);

    const std::vector<Layer>& layers() const { return layers_; }
    // The layer holding a file: the deepest layer folder above it; -1 when none does.
    int layerOf(const std::filesystem::path& file) const;
    // Whether layer `from` may include a file of layer `to`: the same layer, or one its
    // targets link, directly or not.
    bool mayInclude(int from, int to) const;
    std::string describe(int layer, const std::filesystem::path& root) const;   // "engine/scene (rtgi_scene)"

private:
    std::vector<Layer> layers_;
    // reach_[l]: the layers l may include, worked out on the first question after an add().
    mutable std::vector<std::set<int>> reach_;
};

struct LayerReport {
    std::size_t files = 0;            // source files read under engine/ and backends/
    std::size_t projectIncludes = 0;  // includes that found a file of some layer
    std::vector<std::string> violations;   // "file:line: what is wrong"
};

// Every C++ source and header under root/engine and root/backends.
LayerReport checkLayers(const LayerMap& map, const std::filesystem::path& root);

} // namespace rtgi::test
