#include "LayerCheck.h"

#include <algorithm>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "core/Error.h"

namespace fs = std::filesystem;

namespace rtgi::test {
namespace {

std::vector<std::string> splitList(const std::string& s) {
    std::vector<std::string> out;
    std::stringstream in(s);
    for (std::string item; std::getline(in, item, ';');)
        if (!item.empty()) out.push_back(item);
    return out;
}

bool isUnder(const fs::path& file, const fs::path& folder) {
    auto f = file.begin();
    for (auto d = folder.begin(); d != folder.end(); ++d, ++f)
        if (f == file.end() || *f != *d) return false;
    return true;
}

bool isSource(const fs::path& p) {
    static const std::set<std::string> kExtensions{".h", ".hpp", ".hh", ".inl", ".c", ".cc", ".cpp", ".cxx"};
    return kExtensions.count(p.extension().string()) > 0;
}

struct Include {
    bool quoted = false;
    std::string name;
};

// A preprocessor include line: optional blanks, '#', optional blanks, "include", optional
// blanks, then "name" or <name>. Anything else (a comment, code, #include_next) is not one.
std::optional<Include> parseInclude(const std::string& line) {
    std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[i] != '#') return std::nullopt;
    i = line.find_first_not_of(" \t", i + 1);
    if (i == std::string::npos || line.compare(i, 7, "include") != 0) return std::nullopt;
    i = line.find_first_not_of(" \t", i + 7);
    if (i == std::string::npos || (line[i] != '"' && line[i] != '<')) return std::nullopt;
    const char close = line[i] == '"' ? '"' : '>';
    const std::size_t end = line.find(close, i + 1);
    if (end == std::string::npos || end == i + 1) return std::nullopt;
    return Include{line[i] == '"', line.substr(i + 1, end - i - 1)};
}

std::optional<fs::path> resolve(const Include& inc, const fs::path& from, const std::vector<fs::path>& includePath) {
    std::error_code ec;
    auto existing = [&](const fs::path& p) -> std::optional<fs::path> {
        if (fs::is_regular_file(p, ec)) return fs::weakly_canonical(p, ec);
        return std::nullopt;
    };
    if (inc.quoted)
        if (auto p = existing(from.parent_path() / inc.name)) return p;
    for (const fs::path& dir : includePath)
        if (auto p = existing(dir / inc.name)) return p;
    return std::nullopt;
}

} // namespace

LayerMap LayerMap::read(const fs::path& manifest) {
    std::ifstream in(manifest);
    if (!in) throw Error(manifest.string(), "cannot open the layer manifest (cmake/Layers.cmake writes it at configure)");
    LayerMap map;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) {
        if (line.empty()) continue;
        std::vector<std::string> fields;
        std::stringstream row(line);
        for (std::string f; std::getline(row, f, '\t');) fields.push_back(f);
        if (fields.size() < 2 || fields[0].empty() || fields[1].empty())
            throw Error(manifest.string() + ":" + std::to_string(n), "expected 'target<TAB>folder<TAB>links<TAB>includes'");
        std::vector<fs::path> includes;
        for (const std::string& d : splitList(fields.size() > 3 ? fields[3] : "")) includes.emplace_back(d);
        map.add(fields[0], fields[1], splitList(fields.size() > 2 ? fields[2] : ""), includes);
    }
    if (map.layers_.empty()) throw Error(manifest.string(), "names no library target");
    return map;
}

void LayerMap::add(const std::string& target, const fs::path& folder, const std::vector<std::string>& links,
                   const std::vector<fs::path>& includePath) {
    std::error_code ec;
    const fs::path canonical = fs::weakly_canonical(folder, ec);
    auto it = std::find_if(layers_.begin(), layers_.end(), [&](const Layer& l) { return l.folder == canonical; });
    if (it == layers_.end()) {
        layers_.push_back({.folder = canonical});
        it = layers_.end() - 1;
    }
    it->targets.push_back(target);
    it->links.insert(links.begin(), links.end());
    reach_.clear();
    for (const fs::path& d : includePath) it->includePath.push_back(fs::weakly_canonical(d, ec));
}

int LayerMap::layerOf(const fs::path& file) const {
    int best = -1;
    std::size_t depth = 0;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
        const std::size_t d = std::size_t(std::distance(layers_[i].folder.begin(), layers_[i].folder.end()));
        if (isUnder(file, layers_[i].folder) && (best < 0 || d > depth)) {
            best = int(i);
            depth = d;
        }
    }
    return best;
}

bool LayerMap::mayInclude(int from, int to) const {
    if (reach_.empty()) {
        // Each layer itself and every layer reachable through its targets' links.
        std::map<std::string, int> layerOfTarget;
        for (std::size_t i = 0; i < layers_.size(); ++i)
            for (const std::string& t : layers_[i].targets) layerOfTarget[t] = int(i);
        reach_.resize(layers_.size());
        for (std::size_t from0 = 0; from0 < layers_.size(); ++from0) {
            std::set<int>& seen = reach_[from0];
            seen.insert(int(from0));
            std::vector<int> open{int(from0)};
            while (!open.empty()) {
                const int l = open.back();
                open.pop_back();
                for (const std::string& t : layers_[std::size_t(l)].links) {
                    auto it = layerOfTarget.find(t);
                    if (it != layerOfTarget.end() && seen.insert(it->second).second) open.push_back(it->second);
                }
            }
        }
    }
    return reach_[std::size_t(from)].count(to) > 0;
}

std::string LayerMap::describe(int layer, const fs::path& root) const {
    const Layer& l = layers_[std::size_t(layer)];
    std::string targets;
    for (const std::string& t : l.targets) targets += (targets.empty() ? "" : ", ") + t;
    return l.folder.lexically_relative(root).string() + " (" + targets + ")";
}

LayerReport checkLayers(const LayerMap& map, const fs::path& sourceRoot) {
    std::error_code ec;
    const fs::path root = fs::weakly_canonical(sourceRoot, ec);
    LayerReport report;
    std::vector<fs::path> files;
    for (const char* top : {"engine", "backends"}) {
        if (!fs::is_directory(root / top)) {
            report.violations.push_back((root / top).string() + ": missing");
            continue;
        }
        for (const auto& e : fs::recursive_directory_iterator(root / top))
            if (e.is_regular_file() && isSource(e.path())) files.push_back(fs::weakly_canonical(e.path(), ec));
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& file : files) {
        ++report.files;
        const std::string rel = file.lexically_relative(root).string();
        const int layer = map.layerOf(file);
        if (layer < 0) {
            report.violations.push_back(rel + ": in no layer (no library target is defined in its folder or above it)");
            continue;
        }
        std::ifstream in(file);
        std::string line;
        for (int n = 1; std::getline(in, line); ++n) {
            const auto inc = parseInclude(line);
            if (!inc) continue;
            const auto found = resolve(*inc, file, map.layers()[std::size_t(layer)].includePath);
            if (!found || !(isUnder(*found, root / "engine") || isUnder(*found, root / "backends"))) continue;
            const int target = map.layerOf(*found);
            ++report.projectIncludes;
            if (target >= 0 && map.mayInclude(layer, target)) continue;
            const std::string spelled = inc->quoted ? "\"" + inc->name + "\"" : "<" + inc->name + ">";
            report.violations.push_back(rel + ":" + std::to_string(n) + ": includes " + spelled + " (" +
                                        found->lexically_relative(root).string() + "), but " + map.describe(layer, root) +
                                        (target < 0 ? " cannot include a file of no layer"
                                                    : " does not link " + map.describe(target, root)));
        }
    }
    return report;
}

} // namespace rtgi::test
