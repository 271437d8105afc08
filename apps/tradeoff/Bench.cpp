#include "Bench.h"

#include <chrono>
#include <string>
#include <vector>

namespace rtgi::tradeoff {
namespace {

// Which timed passes are the AO's cost: everything but the G-buffer and the composite, so
// a technique's passes, the blur and any denoise or temporal pass a technique or the
// renderer adds all count without naming them here.
bool isAoPass(const std::string& pass) { return pass != "gbuffer" && pass != "composite"; }

} // namespace

Bench::Bench(int width, int height, const std::string& backend)
    : COffscreenRenderer({.backend = backend, .width = std::uint32_t(width), .height = std::uint32_t(height), .debug = false,
                          .label = "tradeoff.frame"}) {}

Timing Bench::run(const ao::AOSettings& s, int warmup, int frames) {
    ao().setFusedPasses(false);
    ao().setSettings(s);
    // A setting that needs no rebuild (strength, a parameter) keeps the temporal history:
    // each measurement starts its own, so no frame of the last setting is blended in.
    ao().resetHistory();
    // passTimesMs() reports the frame two before: two more frames before timing, so
    // no timed value comes from a warm-up frame (the first after a rebuild includes
    // llvmpipe's shader compilation).
    for (int i = 0; i < warmup + 2; ++i) renderFrame();
    context().finish();
    std::vector<double> total, aoOnly, wall;
    for (int i = 0; i < frames; ++i) {
        const auto t0 = std::chrono::steady_clock::now();
        renderFrame();
        context().finish();
        wall.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        const auto& times = ao().passTimesMs();
        if (times.empty()) continue;
        double sum = 0, aoSum = 0;
        for (const auto& p : times) {
            sum += p.ms;
            if (isAoPass(p.pass)) aoSum += p.ms;
        }
        total.push_back(sum);
        aoOnly.push_back(aoSum);
    }
    return {Spread::of(total), Spread::of(aoOnly), Spread::of(wall)};
}

} // namespace rtgi::tradeoff
