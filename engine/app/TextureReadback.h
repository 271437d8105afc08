#pragma once
// A texture read back as an image, rows top first (as image files store them): the one
// place the engine's readbacks are put in file order.
//
//     CImage frame = readRGBA8Image(device, frameTexture);        // screenshots, goldens
//     FloatImage ao = readFloatImage(device, occlusionTexture, 1);  // R32F; 4: RGBA32F
//
// An invalid handle gives an empty image; a readback the device refuses throws rtgi::Error.
#include <cstddef>
#include <vector>

#include "model/Image.h"
#include "render/CRenderDevice.h"

namespace rtgi {

// Float pixels, rows top first: width * height * channels values.
struct FloatImage {
    int width = 0, height = 0, channels = 1;
    std::vector<float> pixels;
    float at(int x, int y, int c = 0) const {
        return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)];
    }
};

FloatImage readFloatImage(render::CRenderDevice& device, render::TextureHandle texture, int channels);
CImage readRGBA8Image(render::CRenderDevice& device, render::TextureHandle texture);

} // namespace rtgi
