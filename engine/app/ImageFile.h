#pragma once
// Writing images (screenshots, AO buffers) through OpenImageIO; the format comes from the
// extension: .png .jpg .bmp .tga .tif .exr and whatever else OIIO writes.
//
// Files are written to a temporary name beside the target and renamed into place, so a
// failure or a kill mid-write never leaves a partial file or spoils an existing one.
//
//     writeImage("shot.png", w, h, 4, rgbaTopRowFirst.data());
//     writeImageFloat("ao.exr", w, h, 1, occlusion.data());   // 16-bit PNG if .png
#include <cstdint>
#include <filesystem>
#include <vector>

namespace rtgi {

// Throws rtgi::Error naming the file and OIIO's reason.
void writeImage(const std::filesystem::path& path, int width, int height, int channels, const std::uint8_t* pixels);
void writeImageFloat(const std::filesystem::path& path, int width, int height, int channels, const float* pixels);
// Any OIIO-readable file as 8-bit RGBA, top row first (grey replicated, alpha 255 if absent).
void readImageRGBA8(const std::filesystem::path& path, int& width, int& height, std::vector<std::uint8_t>& rgba);

} // namespace rtgi
