#pragma once
// CPU-side images for textures: RGBA8, rows top to bottom, loaded through OpenImageIO
// (BMP, TGA, JPEG, PNG and whatever else OIIO reads). The GPU upload is the renderer's.
//
//     rtgi::CImage img = rtgi::loadImage(model.textures[i].path);
//     if (img.fallback) ...;   // missing or broken: a warning was logged, pixels are a checker
//     upload(img.width, img.height, img.pixels.data());
//
// A texture that cannot be read never fails a model load: the caller gets a visible
// 8x8 magenta/black checker (64x64 pixels) instead, and rtgi::logWarning says why. So
// does one whose header declares more than limits::kMaxTextureSide pixels a side
// (LoadLimits.h), before anything is decoded; at most 4 channels are read.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rtgi {

struct CImage {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4, RGBA
    bool fallback = false;             // true: the checker stands in for a missing image
    std::filesystem::path source;
};

// Never throws for a bad file; see above.
CImage loadImage(const std::filesystem::path& path);
// The fallback checker, 64x64.
CImage fallbackImage();

} // namespace rtgi
