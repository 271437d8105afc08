#pragma once
// The demo's anisotropic filtering, chosen by what it costs on the device in use: GPUs
// filter anisotropically in their texture units almost for free, while llvmpipe does it
// in the fragment shader (4x made Sponza's G-buffer pass about 3x slower there,
// docs/benchmarks.md).
//
//     const AnisotropyCost cost = measureAnisotropyCost(device(), resources(), 1280, 720);
//     scene().setMaterialAnisotropy(chooseAnisotropy(cost));
//
// The probe draws one full-screen triangle (at the frame's size, at most 256x256) that
// reads a mipmapped texture with footprints 8 times longer than wide
// (shaders/anisotropy_probe.frag), with the material sampler at 1x and at 4x in turn, and
// takes the median time of each, wall clock from an idle device to the draw's end
// (AnisotropyProbe.cpp says why not timer queries). The difference is what 4x adds to one full screen of steeply seen
// texture, scaled to the frame's pixels: about what it adds to a G-buffer pass with
// little overdraw. On llvmpipe it takes a few tenths of a second at start, most of it
// compiling the two shader variants.
#include <cstdint>
#include <string>

#include "core/CResourceManager.h"
#include "render/CRenderDevice.h"

namespace rtgi::demo {

struct AnisotropyCost {
    double offMs = 0;           // the probe at 1x (ms, median)
    double fourMs = 0;          // at 4x
    bool measured = false;      // false: the probe could not run (then 4x is kept)
    std::uint32_t width = 0, height = 0;             // the frame's size
    std::uint32_t probeWidth = 0, probeHeight = 0;   // the probe's
    // What 4x adds a frame: the probe's difference scaled from its pixels to the frame's.
    double extraMs() const {
        const double probe = double(probeWidth) * double(probeHeight), frame = double(width) * double(height);
        return (fourMs - offMs) * (probe > 0 ? frame / probe : 1.0);
    }
};

// 4x is kept when it adds at most this much a frame: 6 % of a 60 Hz frame's 16.7 ms.
inline constexpr double kAnisotropyBudgetMs = 1.0;

// 4 when `cost` was not measured or 4x adds at most kAnisotropyBudgetMs, else 1.
std::uint32_t chooseAnisotropy(const AnisotropyCost& cost);

// Runs the probe (3 draws at each level after one of each to warm up); throws
// rtgi::Error when its shader does not build.
AnisotropyCost measureAnisotropyCost(render::CRenderDevice& device, const CResourceManager& resources,
                                     std::uint32_t width, std::uint32_t height);

// "anisotropic filtering 1x (4x adds 214.60 ms a frame at 1280x720; probe at 256x256:
// 0.73 against 12.39 ms; kept when it adds at most 1.00 ms)", the demo's startup line.
std::string describeAnisotropy(std::uint32_t level, const AnisotropyCost& cost);

} // namespace rtgi::demo
