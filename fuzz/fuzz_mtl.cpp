// libFuzzer harness for the MTL parser alone (parseMtl): any text gives materials or an
// rtgi::Error naming the line. Parsed values are as the format allows: finite colours,
// opacity in [0, 1].
#include <cmath>

#include "FuzzSupport.h"
#include "model/MtlParser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    std::vector<rtgi::MtlMaterial> mats;
    try {
        mats = rtgi::parseMtl(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.mtl");
    } catch (const rtgi::Error&) {
        return 0;
    }
    for (const auto& m : mats) {
        const auto& mat = m.material;
        for (int k = 0; k < 3; ++k)
            rtgi::fuzz::check(std::isfinite(mat.ambient[k]) && std::isfinite(mat.diffuse[k]) && std::isfinite(mat.specular[k]),
                              "material '" + mat.name + "' has a colour that is not finite");
        rtgi::fuzz::check(std::isfinite(mat.shininess), "material '" + mat.name + "' has a shininess that is not finite");
        rtgi::fuzz::check(mat.opacity >= 0.0f && mat.opacity <= 1.0f, "material '" + mat.name + "' has opacity outside [0, 1]");
        for (int t : mat.textures) rtgi::fuzz::check(t == -1, "parseMtl set a texture index");
    }
    return 0;
}
