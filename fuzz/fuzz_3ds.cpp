// libFuzzer harness for the 3DS parser (C3dsModel): any bytes give a model that passes
// validate() or an rtgi::Error, never a crash, hang or sanitizer report.
#include <optional>

#include "FuzzSupport.h"
#include "model/C3dsModel.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    std::optional<rtgi::C3dsModel> m;
    try {
        m.emplace(rtgi::fuzz::bytes(data, size), "fuzz.3ds");
    } catch (const rtgi::Error&) {
        return 0;
    }
    rtgi::fuzz::validated(*m);
    return 0;
}
