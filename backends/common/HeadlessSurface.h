#pragma once
// A surface with a size and nothing to show: what headless backends (null, Vulkan without a
// window) hand out beside their device, so applications size their targets the same way.
#include <cstdint>
#include <string>
#include <utility>

#include "render/BackendRegistry.h"

namespace rtgi::backends {

class HeadlessSurface final : public render::IPresentationSurface {
public:
    HeadlessSurface(std::uint32_t width, std::uint32_t height, std::string name)
        : w_(width), h_(height), name_(std::move(name)) {}
    std::uint32_t width() const override { return w_; }
    std::uint32_t height() const override { return h_; }
    bool windowed() const override { return false; }
    std::string name() const override { return name_; }

private:
    std::uint32_t w_, h_;
    std::string name_;
};

} // namespace rtgi::backends
