#include "app/TextureReadback.h"

#include <cstring>
#include <string>

#include "core/Error.h"
#include "render/CRenderContext.h"

namespace rtgi {
using namespace render;

namespace {
// The interface returns rows top first, as image files store them.
template <class T>
std::vector<T> readTopFirst(CRenderDevice& device, TextureHandle texture, ReadFormat format, int channels, int& width,
                            int& height) {
    const auto* rec = device.texture(texture);
    if (!rec) return {};
    std::vector<std::byte> px;
    if (!device.context().readPixels(texture, px, format))
        throw Error("readback", "cannot read a " + std::to_string(rec->width) + "x" + std::to_string(rec->height) +
                                    " texture back");
    width = int(rec->width);
    height = int(rec->height);
    std::vector<T> out(std::size_t(width) * std::size_t(height) * std::size_t(channels));
    std::memcpy(out.data(), px.data(), out.size() * sizeof(T));
    return out;
}
} // namespace

FloatImage readFloatImage(CRenderDevice& device, TextureHandle texture, int channels) {
    FloatImage img;
    img.channels = channels;
    img.pixels = readTopFirst<float>(device, texture, channels == 1 ? ReadFormat::R32F : ReadFormat::RGBA32F, channels,
                                     img.width, img.height);
    return img;
}

CImage readRGBA8Image(CRenderDevice& device, TextureHandle texture) {
    CImage img;
    img.pixels = readTopFirst<std::uint8_t>(device, texture, ReadFormat::RGBA8, 4, img.width, img.height);
    return img;
}

} // namespace rtgi
