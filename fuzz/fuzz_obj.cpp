// libFuzzer harness for the obj parser: any bytes must give a model that validates or
// an rtgi::Error, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/Error.h"
#include "core/Log.h"
#include "model/CObjModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    try {
        // Split at the first NUL: OBJ before, its MTL library after (as tinyobjloader's
        // fuzzer does), so both parsers are reached.
        std::size_t cut = 0;
        while (cut < bytes.size() && bytes[cut] != std::byte{0}) ++cut;
        auto obj = bytes.first(cut);
        auto mtl = cut < bytes.size() ? bytes.subspan(cut + 1) : std::span<const std::byte>{};
        rtgi::LoadOptions opt;
        opt.readFile = [mtl](const std::string&) -> std::optional<std::vector<std::byte>> {
            return std::vector<std::byte>(mtl.begin(), mtl.end());
        };
        rtgi::CObjModel m(obj, "fuzz.obj", opt);
        m.validate();
    } catch (const rtgi::Error&) {
    }
    return 0;
}
