#include "model/Image.h"

#include <OpenImageIO/imageio.h>

#include "core/Log.h"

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
    // 16k x 16k is the largest texture any GL we target takes; a bigger header is broken.
    if (spec.width <= 0 || spec.height <= 0 || spec.width > 16384 || spec.height > 16384 ||
        spec.nchannels <= 0 || spec.nchannels > 64)
        return fail(path, "unusable size " + std::to_string(spec.width) + "x" + std::to_string(spec.height));
    const int w = spec.width, h = spec.height, c = spec.nchannels;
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
