#include "render/BackendRegistry.h"

#include <algorithm>

#include "core/Error.h"

namespace rtgi::render {
namespace {
std::vector<BackendEntry>& table() {
    static std::vector<BackendEntry> entries;
    return entries;
}
} // namespace

void registerBackend(BackendEntry entry) {
    auto& t = table();
    auto it = std::find_if(t.begin(), t.end(), [&](auto& e) { return e.name == entry.name; });
    if (it != t.end()) *it = std::move(entry);
    else t.push_back(std::move(entry));
}

const std::vector<BackendEntry>& registeredBackends() { return table(); }

BackendInstance createBackend(const std::string& name, const BackendOptions& options) {
    for (auto& e : table())
        if (e.name == name) return e.create(options);
    std::string known;
    for (auto& e : table()) known += (known.empty() ? "" : ", ") + e.name;
    throw Error("backend '" + name + "' is not registered (registered: " + (known.empty() ? "none" : known) + ")");
}

} // namespace rtgi::render
