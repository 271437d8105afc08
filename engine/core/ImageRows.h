#pragma once
// Image rows are stored top row first everywhere in the engine: image files, CPU images,
// texture data and readbacks at the render interface. Some data counts rows upwards, as
// clip space and texture coordinates do (v = 0 is the bottom row): an atlas addressed by
// v = row / height, an MD2 skin's t, the reference AO's pixel order. flipRows turns one
// order into the other, for any pixel type and channel count.
//
//     std::vector<std::uint8_t> upwards = flipRows(topFirst, width, height, 4);
#include <algorithm>
#include <cstddef>
#include <vector>

namespace rtgi {

template <class T>
std::vector<T> flipRows(const std::vector<T>& rows, int width, int height, int channels = 1) {
    std::vector<T> out(rows.size());
    const std::size_t row = std::size_t(width) * std::size_t(channels);
    for (int y = 0; y < height; ++y)
        std::copy_n(rows.begin() + std::ptrdiff_t(std::size_t(height - 1 - y) * row), row,
                    out.begin() + std::ptrdiff_t(std::size_t(y) * row));
    return out;
}

} // namespace rtgi
