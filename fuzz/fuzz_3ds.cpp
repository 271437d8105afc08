// libFuzzer harness for the 3ds parser: any bytes must give a model that validates or
// an rtgi::Error, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/Error.h"
#include "core/Log.h"
#include "model/C3dsModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    try {
        rtgi::C3dsModel m(bytes, "fuzz.3ds");
        m.validate();
    } catch (const rtgi::Error&) {
    }
    return 0;
}
