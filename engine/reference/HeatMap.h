#pragma once
// Pictures of AO error, for looking at where an estimate goes wrong.
//
// errorHeatMapRGB8 maps the signed error e = estimate - reference (linear occlusion) of
// each pixel to a diverging colour: blue for e = -range (under-occluded: too bright),
// white for 0, red for e = +range (over-occluded: too dark), clamped beyond. Background
// pixels (mask 0) are black, a colour the scale never uses. Rows are written in the order
// given: flip bottom-up rows (core/ImageRows.h) first if the file should look upright.
//
//     writeErrorHeatMap("out/ssao-error.png", ssaoAO, ref.ao, g.covered, w, h, 0.25f);
//     writeVisibilityImage("out/reference.png", ref.ao, g.covered, w, h);
//
// The writers use OpenImageIO (format from the extension) and throw rtgi::Error on
// failure or mismatched sizes.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace rtgi::reference {

std::vector<std::uint8_t> errorHeatMapRGB8(std::span<const float> estimate, std::span<const float> reference,
                                           std::span<const std::uint8_t> mask, int width, int height,
                                           float range = 0.25f);

void writeErrorHeatMap(const std::filesystem::path& file, std::span<const float> estimate,
                       std::span<const float> reference, std::span<const std::uint8_t> mask, int width,
                       int height, float range = 0.25f);

// The AO image as people look at it: visibility 1 - AO, sRGB-encoded, 8-bit grey;
// background black.
void writeVisibilityImage(const std::filesystem::path& file, std::span<const float> ao,
                          std::span<const std::uint8_t> mask, int width, int height);

// Writes width*height*channels 8-bit values. Throws rtgi::Error.
void writeImage8(const std::filesystem::path& file, std::span<const std::uint8_t> pixels, int width, int height,
                 int channels);

} // namespace rtgi::reference
