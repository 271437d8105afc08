#pragma once
// The renderer every stage of rtgi-tradeoff draws with, and the timing of one AO setting on
// whatever view it shows. GL on EGL by default (or --backend's), without debug checks: the
// timings are the tool's product.
//
//     Bench bench(256, 256);
//     setView(bench, scene, view);                          // ViewData.h
//     const Timing t = bench.run(settings, warmup, frames); // then readOcclusion(...) reads the AO
#include <string>

#include "Measurement.h"
#include "ao/AOSettings.h"
#include "app/COffscreenRenderer.h"

namespace rtgi::tradeoff {

struct Bench : COffscreenRenderer {
    // `backend`: a name registered in render/BackendRegistry.h (rtgi-tradeoff --backend).
    Bench(int width, int height, const std::string& backend = "gl");

    // Renders warm-up then timed frames; GPU times are sums of passTimesMs. Every AO step
    // runs as a timed pass of its own (the renderer unfused): fused, the composite would do
    // the blur's vertical taps and the half-resolution upsample, and their cost would not
    // count as the AO's. The AO buffers are the same either way (tests/ao/fused_passes_test.cpp).
    Timing run(const ao::AOSettings& s, int warmup, int frames);
};

} // namespace rtgi::tradeoff
