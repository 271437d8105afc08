#include "model/Image.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>

#include "core/Log.h"
#include "model/LoadLimits.h"

namespace rtgi {

CImage fallbackImage() {
    CImage img;
    img.width = img.height = 64;
    img.fallback = true;
    img.pixels.resize(64 * 64 * 4);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            bool on = ((x / 8) + (y / 8)) % 2 == 0;
            std::uint8_t* p = &img.pixels[std::size_t(y * 64 + x) * 4];
            p[0] = on ? 255 : 0;
            p[1] = 0;
            p[2] = on ? 255 : 0;
            p[3] = 255;
        }
    return img;
}

namespace {
CImage fail(const std::filesystem::path& path, const std::string& why) {
    logWarning("texture " + path.string() + ": " + why + "; using the fallback checker");
    CImage img = fallbackImage();
    img.source = path;
    return img;
}
} // namespace

CImage loadImage(const std::filesystem::path& path) {
    if (path.empty()) return fail(path, "no file");
    auto in = OIIO::ImageInput::open(path.string());
    if (!in) return fail(path, OIIO::geterror().empty() ? "cannot open" : OIIO::geterror());
    const OIIO::ImageSpec& spec = in->spec();
    // Checked before a pixel is decoded: the header alone may declare any size.
    if (spec.width <= 0 || spec.height <= 0 || spec.width > limits::kMaxTextureSide ||
        spec.height > limits::kMaxTextureSide)
        return fail(path, "size " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                              " is outside 1.." + std::to_string(limits::kMaxTextureSide) + " a side");
    if (spec.nchannels <= 0 || spec.nchannels > limits::kMaxTextureChannels)
        return fail(path, "channel count " + std::to_string(spec.nchannels) + " is outside 1.." +
                              std::to_string(limits::kMaxTextureChannels));
    // RGBA at most: channels beyond the fourth are never read, so they cost nothing.
    const int w = spec.width, h = spec.height, c = std::min(spec.nchannels, 4);
    std::vector<std::uint8_t> raw(std::size_t(w) * std::size_t(h) * std::size_t(c));
    if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::UINT8, raw.data())) {
        std::string e = in->geterror();
        return fail(path, e.empty() ? "cannot decode" : e);
    }
    in->close();
    CImage img;
    img.width = w;
    img.height = h;
    img.source = path;
    img.pixels.resize(std::size_t(w) * std::size_t(h) * 4);
    for (std::size_t i = 0, n = std::size_t(w) * std::size_t(h); i < n; ++i) {
        const std::uint8_t* s = &raw[i * std::size_t(c)];
        std::uint8_t* d = &img.pixels[i * 4];
        if (c >= 3) { d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; d[3] = c >= 4 ? s[3] : 255; }
        else { d[0] = d[1] = d[2] = s[0]; d[3] = c == 2 ? s[1] : 255; }
    }
    return img;
}

} // namespace rtgi
