#pragma once
// Float readback of a texture for render tests: R32F (first channel) or RGBA32F, rows
// top first as the render interface gives them. A failed readback is a test failure and
// an empty vector.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "render/CRenderContext.h"

namespace rtgi::test {

inline std::vector<float> readFloats(render::CRenderContext& ctx, render::TextureHandle t, render::ReadFormat format) {
    std::vector<std::byte> px;
    EXPECT_TRUE(ctx.readPixels(t, px, format));
    std::vector<float> out(px.size() / 4);
    if (!out.empty()) std::memcpy(out.data(), px.data(), px.size());
    return out;
}

} // namespace rtgi::test
