#include "reference/HeatMap.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Error.h"
#include "reference/Metrics.h"

namespace rtgi::reference {
namespace {

std::uint8_t to8(double v) { return std::uint8_t(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); }

void checkSizes(const char* who, std::size_t a, std::size_t b, std::size_t mask, int width, int height) {
    if (width <= 0 || height <= 0) throw Error(who, "image size must be positive");
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (a != n || b != n || mask != n) throw Error(who, "array sizes do not match " + std::to_string(width) + "x" + std::to_string(height));
}

} // namespace

std::vector<std::uint8_t> errorHeatMapRGB8(std::span<const float> estimate, std::span<const float> reference,
                                           std::span<const std::uint8_t> mask, int width, int height, float range) {
    checkSizes("errorHeatMapRGB8", estimate.size(), reference.size(), mask.size(), width, height);
    if (!(range > 0.0f)) throw Error("errorHeatMapRGB8", "range must be > 0");
    std::vector<std::uint8_t> rgb(3 * estimate.size(), 0);
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        if (!mask[i]) continue;
        const double e = double(estimate[i]) - double(reference[i]);
        const double t = std::isnan(e) ? 1.0 : std::clamp(e / range, -1.0, 1.0); // NaN shows as full red
        const double r = t < 0 ? 1.0 + t : 1.0, g = 1.0 - std::abs(t), b = t > 0 ? 1.0 - t : 1.0;
        rgb[3 * i] = to8(r);
        rgb[3 * i + 1] = to8(g);
        rgb[3 * i + 2] = to8(b);
    }
    return rgb;
}

void writeImage8(const std::filesystem::path& file, std::span<const std::uint8_t> pixels, int width, int height, int channels) {
    if (width <= 0 || height <= 0 || channels <= 0 || pixels.size() != std::size_t(width) * std::size_t(height) * std::size_t(channels))
        throw Error(file.string(), "image data does not match its size");
    if (file.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(file.parent_path(), ec);
    }
    auto out = OIIO::ImageOutput::create(file.string());
    if (!out) throw Error(file.string(), "no image writer for this extension: " + OIIO::geterror());
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    if (!out->open(file.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, pixels.data()) || !out->close())
        throw Error(file.string(), "cannot write image: " + out->geterror());
}

void writeErrorHeatMap(const std::filesystem::path& file, std::span<const float> estimate, std::span<const float> reference,
                       std::span<const std::uint8_t> mask, int width, int height, float range) {
    writeImage8(file, errorHeatMapRGB8(estimate, reference, mask, width, height, range), width, height, 3);
}

void writeVisibilityImage(const std::filesystem::path& file, std::span<const float> ao, std::span<const std::uint8_t> mask,
                          int width, int height) {
    checkSizes("writeVisibilityImage", ao.size(), ao.size(), mask.size(), width, height);
    std::vector<std::uint8_t> grey(ao.size(), 0);
    for (std::size_t i = 0; i < ao.size(); ++i)
        if (mask[i]) grey[i] = to8(srgbEncode(1.0 - double(ao[i])));
    writeImage8(file, grey, width, height, 1);
}

} // namespace rtgi::reference
