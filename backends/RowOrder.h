#pragma once
// Image rows reversed, for backends whose GPU memory counts rows from the bottom (GL, and the
// Vulkan driver, which keeps GL's layout: see gl/GLRowOrder.h and vulkan/VulkanDriver.h),
// while the render interface counts them from the top.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

namespace rtgi::backends {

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

// A bottom-row-first copy of top-row-first data (and the other way round).
inline std::vector<std::byte> rowsReversed(const void* data, std::size_t rowBytes, std::size_t rows) {
    std::vector<std::byte> out(rowBytes * rows);
    const auto* p = static_cast<const std::byte*>(data);
    for (std::size_t r = 0; r < rows; ++r) std::memcpy(out.data() + (rows - 1 - r) * rowBytes, p + r * rowBytes, rowBytes);
    return out;
}

} // namespace rtgi::backends
