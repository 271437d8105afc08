#pragma once
// What every harness in fuzz/ shares. A harness is one LLVMFuzzerTestOneInput: it feeds
// the bytes to one parser, lets rtgi::Error through (bad input must give one) and checks
// what the parser promises of a successful result; a broken promise is a finding:
//
//     extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
//         rtgi::fuzz::quietLog();
//         std::optional<rtgi::CObjModel> m;
//         try { m.emplace(rtgi::fuzz::bytes(data, size), "fuzz.obj"); } catch (const rtgi::Error&) { return 0; }
//         rtgi::fuzz::validated(*m);
//         return 0;
//     }
//
// The same harness runs under libFuzzer (fuzz/CMakeLists.txt, clang) and under the corpus
// replay test (ReplayMain.cpp, any compiler), so it must not rely on either.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "core/Error.h"
#include "core/Log.h"

namespace rtgi::fuzz {

// Loaders warn on every odd input; millions of warnings would drown libFuzzer's output.
inline void quietLog() {
    static ScopedLogSink quiet([](LogLevel, std::string_view) {});
}

inline std::span<const std::byte> bytes(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const std::byte*>(data), size};
}

inline std::string text(const std::uint8_t* data, std::size_t size) {
    return std::string(reinterpret_cast<const char*>(data), size);
}

// A finding: prints it and aborts, which libFuzzer records as a crash with the input and
// the replay test reports as a failed run.
[[noreturn]] inline void finding(std::string_view what) {
    std::fprintf(stderr, "fuzz finding: %.*s\n", int(what.size()), what.data());
    std::fflush(stderr);
    std::abort();
}

inline void check(bool ok, std::string_view what) {
    if (!ok) finding(what);
}

// A model a loader returned must pass its own invariants (C3DModel::validate): a loader
// that builds a broken model instead of throwing is a finding, not bad input.
template <class Model>
void validated(const Model& m) {
    try {
        m.validate();
        (void)m.summary();
    } catch (const Error& e) {
        finding(std::string("a loaded model fails validate(): ") + e.what());
    }
}

} // namespace rtgi::fuzz
