#pragma once
// A time-versus-error scatter (x: milliseconds on a log scale, y: dB) drawn into an RGB8 image with plain rasterisation: axes,
// ticks with small digit labels (a built-in 3x5 font), points coloured by series, and a
// polyline through the Pareto front with its points ringed.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rtgi::tradeoff {

struct PlotPoint {
    double x = 0, y = 0;   // x: milliseconds, y: PSNR dB
    int series = 0;        // colour index into kSeriesColours
    bool pareto = false;
};

inline constexpr std::array<std::array<std::uint8_t, 3>, 8> kSeriesColours = {{
    {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
    {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
}};

struct PlotImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;   // rows top first
};

PlotImage drawScatter(const std::vector<PlotPoint>& points, int width = 900, int height = 560);

} // namespace rtgi::tradeoff
