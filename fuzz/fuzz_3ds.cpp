// libFuzzer harness for the 3DS parser (C3dsModel, through its format row): any bytes give a model that passes
// validate() or an rtgi::Error, never a crash, hang or sanitizer report.
#include <optional>

#include "FuzzSupport.h"
#include "model/C3DModel.h"
#include "model/LoadOptions.h"
#include "model/ModelFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    std::optional<rtgi::C3DModel> m;
    try {
        m.emplace(rtgi::formatInfo(rtgi::ModelFormat::ThreeDS).fromMemory(rtgi::fuzz::bytes(data, size), "fuzz.3ds", {}));
    } catch (const rtgi::Error&) {
        return 0;
    }
    rtgi::fuzz::validated(*m);
    return 0;
}
