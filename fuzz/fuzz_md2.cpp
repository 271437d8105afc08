// libFuzzer harness for the MD2 parser (CMd2Model, through its format row) on whole files: any bytes give a model
// that passes validate() or an rtgi::Error. A model that loads has every frame decoded
// (interpolateMd2 between neighbours, as the animation plays them) to finite positions
// and normals, and animations that lie inside its frames.
#include <cmath>
#include <optional>
#include <vector>

#include "FuzzSupport.h"
#include "model/CMd2Model.h"      // interpolateMd2
#include "model/LoadOptions.h"
#include "model/ModelFormat.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    rtgi::fuzz::quietLog();
    std::optional<rtgi::C3DModel> m;
    try {
        m.emplace(rtgi::formatInfo(rtgi::ModelFormat::Md2).fromMemory(rtgi::fuzz::bytes(data, size), "fuzz.md2", {}));
    } catch (const rtgi::Error&) {
        return 0;
    }
    rtgi::fuzz::validated(*m);
    rtgi::fuzz::check(m->keyframes.has_value() && !m->keyframes->frames.empty(), "an MD2 model without frames");
    const auto& frames = *m->keyframes;
    for (const auto& a : m->animations)
        rtgi::fuzz::check(a.first >= 0 && a.count > 0 && std::size_t(a.first) + std::size_t(a.count) <= frames.frames.size(),
                          "animation '" + a.name + "' outside the frames");
    std::vector<glm::vec3> p, n;
    for (std::size_t f = 0; f < frames.frames.size(); ++f) {
        try {
            rtgi::interpolateMd2(frames, f, (f + 1) % frames.frames.size(), 0.5f, p, n);
        } catch (const rtgi::Error& e) {
            rtgi::fuzz::finding(std::string("frames of a loaded model do not decode: ") + e.what());
        }
        rtgi::fuzz::check(p.size() == m->vertices.size() && n.size() == m->vertices.size(), "decoded frame of the wrong size");
        for (std::size_t i = 0; i < p.size(); ++i)
            for (int k = 0; k < 3; ++k)
                rtgi::fuzz::check(std::isfinite(p[i][k]) && std::isfinite(n[i][k]),
                                  "frame " + std::to_string(f) + " decodes to a position or normal that is not finite");
    }
    return 0;
}
