#include "vulkan/SpirvInterface.h"

#include <map>

namespace rtgi::vulkan {
namespace {

// The few SPIR-V numbers this needs (SPIR-V 1.6 specification, section 3).
constexpr std::uint32_t kOpName = 5, kOpTypePointer = 32, kOpVariable = 59, kOpDecorate = 71;
constexpr std::uint32_t kDecorationLocation = 30;
constexpr std::uint32_t kStorageInput = 1, kStorageOutput = 3;
constexpr std::size_t kHeaderWords = 5;

struct Interface {
    std::map<std::string, std::size_t> locationWord;   // variable name -> index of its Location literal
};

std::string literalString(const std::vector<std::uint32_t>& w, std::size_t first, std::size_t end) {
    std::string s;
    for (std::size_t i = first; i < end; ++i)
        for (int b = 0; b < 4; ++b) {
            const char c = char((w[i] >> (8 * b)) & 0xFF);
            if (c == '\0') return s;
            s += c;
        }
    return s;
}

// The located variables of `storage` class, by name.
Interface interfaceOf(const std::vector<std::uint32_t>& w, std::uint32_t storage) {
    std::map<std::uint32_t, std::string> names;
    std::map<std::uint32_t, std::uint32_t> pointee;        // pointer type -> pointed-to type
    std::map<std::uint32_t, std::size_t> location;         // id -> word of its Location literal
    std::map<std::uint32_t, std::uint32_t> variables;      // variable id -> its pointer type
    for (std::size_t i = kHeaderWords; i < w.size();) {
        const std::uint32_t op = w[i] & 0xFFFF, count = w[i] >> 16;
        if (count == 0 || i + count > w.size()) break;   // malformed: stop, match what was read
        if (op == kOpName && count >= 3) names[w[i + 1]] = literalString(w, i + 2, i + count);
        if (op == kOpTypePointer && count == 4) pointee[w[i + 1]] = w[i + 3];
        if (op == kOpDecorate && count == 4 && w[i + 2] == kDecorationLocation) location[w[i + 1]] = i + 3;
        if (op == kOpVariable && count >= 4 && w[i + 3] == storage) variables[w[i + 2]] = w[i + 1];
        i += count;
    }
    Interface out;
    for (const auto& [id, pointerType] : variables) {
        auto loc = location.find(id);
        if (loc == location.end()) continue;   // built-ins (gl_Position, gl_FragCoord) have no location
        std::string name = names[id];
        if (name.empty()) name = names[pointee[pointerType]];   // an anonymous block instance: its block name
        out.locationWord[name] = loc->second;
    }
    return out;
}

} // namespace

std::string matchLocationsByName(const std::vector<std::uint32_t>& vertex, std::vector<std::uint32_t>& fragment) {
    const Interface outputs = interfaceOf(vertex, kStorageOutput);
    const Interface inputs = interfaceOf(fragment, kStorageInput);
    for (const auto& [name, word] : inputs.locationWord) {
        auto out = outputs.locationWord.find(name);
        if (out == outputs.locationWord.end())
            return "fragment input '" + name + "' is not an output of the vertex shader";
        fragment[word] = vertex[out->second];
    }
    return {};
}

} // namespace rtgi::vulkan
