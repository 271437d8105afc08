#pragma once
// Image rows reversed, for backends whose GPU memory counts rows from the bottom (GL, and the
// Vulkan driver, which keeps GL's layout: see gl/GLRowOrder.h and vulkan/VulkanDriver.h),
// while the render interface counts them from the top.
#include <cstddef>
#include <vector>

namespace rtgi::backends {

// Reverses the order of `rows` rows of `rowBytes` bytes each, in place.
void reverseRows(void* data, std::size_t rowBytes, std::size_t rows);

// A bottom-row-first copy of top-row-first data (and the other way round).
std::vector<std::byte> rowsReversed(const void* data, std::size_t rowBytes, std::size_t rows);

} // namespace rtgi::backends
