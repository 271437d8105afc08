#pragma once
// Checked reads of JSON values for files a user writes (scene files and their sections):
// every mistake throws rtgi::Error naming the file, the JSON pointer of the value and what
// is wrong, e.g. "scenes/a.json: /ao/samples: must be 1 to 256, got 1000".
//
//     JsonReader r(file);
//     r.object(j, "/ao", {"method", "samples"});          // unknown keys are errors
//     int n = r.integer(j["samples"], "/ao/samples");
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/Error.h"

namespace rtgi {

class JsonReader {
public:
    using json = nlohmann::json;
    explicit JsonReader(std::filesystem::path file) : file_(std::move(file)) {}
    const std::filesystem::path& file() const { return file_; }

    [[noreturn]] void fail(const std::string& ptr, const std::string& what) const {
        throw Error(file_.string() + ": " + (ptr.empty() ? "/" : ptr), what);
    }

    const json& object(const json& j, const std::string& ptr, std::initializer_list<const char*> allowed) const {
        return object(j, ptr, std::vector<std::string_view>(allowed.begin(), allowed.end()));
    }
    const json& object(const json& j, const std::string& ptr, const std::vector<std::string_view>& allowed) const {
        if (!j.is_object()) fail(ptr, std::string("expected an object, got ") + j.type_name());
        for (auto it = j.begin(); it != j.end(); ++it)
            if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end())
                fail(ptr + "/" + it.key(), "unknown key '" + it.key() + "' (expected one of: " + joined(allowed) + ")");
        return j;
    }

    double number(const json& j, const std::string& ptr) const {
        if (!j.is_number()) fail(ptr, std::string("expected a number, got ") + j.type_name());
        double v = j.get<double>();
        if (!std::isfinite(v)) fail(ptr, "expected a finite number");
        return v;
    }
    // A number kept as a float: a finite double beyond float's range would become infinity.
    float single(const json& j, const std::string& ptr) const {
        const double v = number(j, ptr);
        if (std::fabs(v) > double(std::numeric_limits<float>::max())) fail(ptr, "out of range for a float, got " + j.dump());
        return float(v);
    }
    float numberIn(const json& j, const std::string& ptr, double lo, double hi, bool loOpen, const char* range) const {
        double v = number(j, ptr);
        if (v < lo || (loOpen && v == lo) || v > hi) fail(ptr, std::string("must be ") + range + ", got " + j.dump());
        return float(v);
    }
    int integer(const json& j, const std::string& ptr) const {
        if (!j.is_number_integer()) {
            if (j.is_number()) fail(ptr, "expected a whole number, got " + j.dump());
            fail(ptr, std::string("expected a whole number, got ") + j.type_name());
        }
        // Far outside any valid range either way; clamped so the range check reports it.
        return int(std::clamp(j.get<long long>(), -1'000'000'000LL, 1'000'000'000LL));
    }
    bool boolean(const json& j, const std::string& ptr) const {
        if (!j.is_boolean()) fail(ptr, std::string("expected true or false, got ") + j.type_name());
        return j.get<bool>();
    }
    std::string string(const json& j, const std::string& ptr) const {
        if (!j.is_string()) fail(ptr, std::string("expected a string, got ") + j.type_name());
        return j.get<std::string>();
    }
    template <class T>
    T choice(const json& j, const std::string& ptr, std::initializer_list<std::pair<const char*, T>> options) const {
        std::vector<std::string_view> names;
        for (auto& [name, value] : options) names.push_back(name);
        return std::data(options)[choiceIndex(j, ptr, names)].second;
    }
    // The index of the string's value among `names`.
    std::size_t choiceIndex(const json& j, const std::string& ptr, const std::vector<std::string_view>& names) const {
        const std::string s = string(j, ptr);
        const auto it = std::find(names.begin(), names.end(), s);
        if (it == names.end()) fail(ptr, "unknown value '" + s + "' (expected one of: " + joined(names) + ")");
        return std::size_t(it - names.begin());
    }
    static std::string joined(const std::vector<std::string_view>& names) {
        std::string list;
        for (std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
        return list;
    }

protected:
    std::filesystem::path file_;
};

} // namespace rtgi
