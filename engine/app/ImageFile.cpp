#include "app/ImageFile.h"

#include <unistd.h>

#include <OpenImageIO/imageio.h>

#include "core/Error.h"

namespace rtgi {
namespace {

void write(const std::filesystem::path& path, int width, int height, int channels, OIIO::TypeDesc pixelType,
           const void* pixels, OIIO::TypeDesc fileType) {
    if (width <= 0 || height <= 0 || channels <= 0) throw Error(path.string(), "cannot write an empty image");
    std::filesystem::path tmp = path;
    tmp.replace_filename("." + path.stem().string() + ".tmp" + std::to_string(::getpid()) + path.extension().string());
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) throw Error(path.string(), "no image writer for this extension: " + OIIO::geterror());
    OIIO::ImageSpec spec(width, height, channels, fileType);
    if (channels == 4) spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(tmp.string(), spec) || !out->write_image(pixelType, pixels) || !out->close()) {
        std::string reason = out->geterror();
        std::error_code ec;
        std::filesystem::remove(tmp, ec);
        throw Error(path.string(), "cannot write image: " + reason);
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw Error(path.string(), "cannot move the written image into place: " + ec.message());
    }
}

} // namespace

void writeImage(const std::filesystem::path& path, int width, int height, int channels, const std::uint8_t* pixels) {
    write(path, width, height, channels, OIIO::TypeDesc::UINT8, pixels, OIIO::TypeDesc::UINT8);
}

void writeImageFloat(const std::filesystem::path& path, int width, int height, int channels, const float* pixels) {
    std::string ext = path.extension().string();
    for (auto& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    // Float formats keep the values; integer formats get 16 bits (PNG, TIFF).
    const bool floatFile = ext == ".exr" || ext == ".hdr" || ext == ".pfm";
    write(path, width, height, channels, OIIO::TypeDesc::FLOAT, pixels,
          floatFile ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT16);
}

} // namespace rtgi

namespace rtgi {

void readImageRGBA8(const std::filesystem::path& path, int& width, int& height, std::vector<std::uint8_t>& rgba) {
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) throw Error(path.string(), "cannot read image: " + OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    width = spec.width;
    height = spec.height;
    const int n = spec.nchannels;
    std::vector<std::uint8_t> px(std::size_t(width) * std::size_t(height) * std::size_t(n));
    if (!in->read_image(0, 0, 0, n, OIIO::TypeDesc::UINT8, px.data())) throw Error(path.string(), "cannot read image: " + in->geterror());
    in->close();
    rgba.assign(std::size_t(width) * std::size_t(height) * 4, 255);
    for (std::size_t i = 0; i < std::size_t(width) * std::size_t(height); ++i)
        for (int c = 0; c < 4; ++c) {
            if (c < n) rgba[i * 4 + std::size_t(c)] = px[i * std::size_t(n) + std::size_t(c)];
            else if (c < 3) rgba[i * 4 + std::size_t(c)] = px[i * std::size_t(n)];   // grey: replicate
        }
}

} // namespace rtgi
