#include "common/RowOrder.h"

#include <cstring>

namespace rtgi::backends {

void reverseRows(void* data, std::size_t rowBytes, std::size_t rows) {
    auto* p = static_cast<std::byte*>(data);
    std::vector<std::byte> tmp(rowBytes);
    for (std::size_t top = 0, bottom = rows ? rows - 1 : 0; top < bottom; ++top, --bottom) {
        std::memcpy(tmp.data(), p + top * rowBytes, rowBytes);
        std::memcpy(p + top * rowBytes, p + bottom * rowBytes, rowBytes);
        std::memcpy(p + bottom * rowBytes, tmp.data(), rowBytes);
    }
}

std::vector<std::byte> rowsReversed(const void* data, std::size_t rowBytes, std::size_t rows) {
    std::vector<std::byte> out(rowBytes * rows);
    const auto* p = static_cast<const std::byte*>(data);
    for (std::size_t r = 0; r < rows; ++r) std::memcpy(out.data() + (rows - 1 - r) * rowBytes, p + r * rowBytes, rowBytes);
    return out;
}

} // namespace rtgi::backends
