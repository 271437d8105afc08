// libFuzzer harness for the md2 parser: any bytes must give a model that validates or
// an rtgi::Error, never a crash, hang or sanitizer report.
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/Error.h"
#include "core/Log.h"
#include "model/CMd2Model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
    try {
        rtgi::CMd2Model m(bytes, "fuzz.md2");
        m.validate();
    } catch (const rtgi::Error&) {
    }
    return 0;
}
