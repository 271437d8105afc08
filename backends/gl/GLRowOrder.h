#pragma once
// GL counts image rows from the bottom (glTexImage2D's first row is t = 0, glReadPixels's
// first row is window y = 0); the render interface counts them from the top. The driver
// converts at the edges, on upload and on readback, and renders in GL's own convention.
//
// Why not render upside down instead (negate clip-space y and flip the front face, as
// ANGLE does for D3D): then every pass's output would sit flipped in texture memory, so
// every shader that samples a rendered texture by coordinate or gl_FragCoord would need
// to agree, and the pictures would differ from GL's by rounding at the edges. Reversing
// rows in the copies the CPU sees keeps the GPU's memory exactly as GL makes it.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace rtgi::gl {

// Reverses the order of `rows` rows of `rowBytes` bytes each, in place.
inline void reverseRows(void* data, std::size_t rowBytes, std::size_t rows) {
    auto* p = static_cast<std::byte*>(data);
    std::vector<std::byte> tmp(rowBytes);
    for (std::size_t top = 0, bottom = rows ? rows - 1 : 0; top < bottom; ++top, --bottom) {
        std::memcpy(tmp.data(), p + top * rowBytes, rowBytes);
        std::memcpy(p + top * rowBytes, p + bottom * rowBytes, rowBytes);
        std::memcpy(p + bottom * rowBytes, tmp.data(), rowBytes);
    }
}

// A bottom-row-first copy of top-row-first data, as glTexImage2D wants it.
inline std::vector<std::byte> rowsReversed(const void* data, std::size_t rowBytes, std::size_t rows) {
    std::vector<std::byte> out(rowBytes * rows);
    const auto* p = static_cast<const std::byte*>(data);
    for (std::size_t r = 0; r < rows; ++r) std::memcpy(out.data() + (rows - 1 - r) * rowBytes, p + r * rowBytes, rowBytes);
    return out;
}

} // namespace rtgi::gl
