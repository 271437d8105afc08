#pragma once
// The window attributes an application reads and sets (thesis 4.2.2), over whatever
// surface the backend presents to. Headless, it still has a size (the frame's).
#include <cstdint>
#include <string>

#include "render/BackendRegistry.h"

namespace rtgi {

class CRenderWindow {
public:
    explicit CRenderWindow(render::IPresentationSurface& surface) : surface_(surface) {}
    std::uint32_t width() const { return surface_.width(); }
    std::uint32_t height() const { return surface_.height(); }
    bool windowed() const { return surface_.windowed(); }
    bool shouldClose() const { return surface_.shouldClose(); }
    void setTitle(const std::string& title) {
        title_ = title;
        surface_.setTitle(title);
    }
    const std::string& title() const { return title_; }
    std::string provider() const { return surface_.name(); }

private:
    render::IPresentationSurface& surface_;
    std::string title_;
};

} // namespace rtgi
