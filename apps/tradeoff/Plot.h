#pragma once
// A time-versus-error scatter that reads on its own, drawn into an RGB8 image: a title,
// axis labels with units, ticks (x: milliseconds on a log scale, y: dB), points coloured
// by series, a legend naming each series' colour, a polyline through the Pareto front with
// its points ringed, and dashed horizontal reference lines (the screen-space limits), each
// labelled. Text is FreeType (TextRaster.h); every string drawn is listed in PlotImage::texts
// with its box, so a test can check that the labels are there and inked.
//
//     PlotSpec spec{.title = "...", .xLabel = "GPU ms", .yLabel = "dB", .series = {"ssao", "haao"},
//                   .lines = {{31.5, "screen-space limit"}}, .font = "DejaVuSans.ttf path"};
//     PlotImage img = drawScatter(points, spec);
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rtgi::tradeoff {

struct PlotPoint {
    double x = 0, y = 0;   // x: milliseconds, y: PSNR dB
    int series = 0;        // index into PlotSpec::series and kSeriesColours
    bool pareto = false;
};

inline constexpr std::array<std::array<std::uint8_t, 3>, 8> kSeriesColours = {{
    {31, 119, 180}, {255, 127, 14}, {44, 160, 44}, {214, 39, 40},
    {148, 103, 189}, {140, 86, 75}, {227, 119, 194}, {127, 127, 127},
}};
// The colours' names, as the report's text gives them.
inline constexpr std::array<const char*, 8> kSeriesColourNames = {"blue", "orange", "green", "red",
                                                                   "purple", "brown", "pink", "grey"};

struct PlotLine {
    double y = 0;
    std::string label;
};

struct PlotSpec {
    std::string title, xLabel, yLabel;
    std::vector<std::string> series;   // legend names, by PlotPoint::series
    std::vector<PlotLine> lines;       // dashed horizontal lines
    std::filesystem::path font;        // a TrueType file (DejaVuSans.ttf)
};

struct PlotText {
    std::string text;
    int x = 0, y = 0, width = 0, height = 0;   // the box it was drawn in (pixels, top-left origin)
};

struct PlotImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;   // rows top first
    std::vector<PlotText> texts;     // every string drawn
};

PlotImage drawScatter(const std::vector<PlotPoint>& points, const PlotSpec& spec, int width = 1100, int height = 640);

} // namespace rtgi::tradeoff
