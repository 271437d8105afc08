#pragma once
// Viewport attributes (thesis 4.2.2): origin, size and the camera that looks through it.
#include <cstdint>

namespace rtgi {

class CCamera;

struct CViewport {
    std::int32_t x = 0, y = 0;
    std::uint32_t width = 0, height = 0;
    CCamera* camera = nullptr;

    float aspect() const { return height ? float(width) / float(height) : 1.0f; }
};

} // namespace rtgi
