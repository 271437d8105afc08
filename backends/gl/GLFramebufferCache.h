#pragma once
// Framebuffer objects for sets of views, made on first use and kept.
//
// Keys are the interface's view handle ids, never GL texture names: GL hands a deleted
// name to the next texture, and a cache keyed on names would return an FBO attached to a
// dead texture (Diligent's FBOCache does the same for the same reason). Destroying a view
// drops every FBO that used it.
#include <array>
#include <cstdint>
#include <map>

#include "gl/GLApi.h"
#include "render/IBackendDriver.h"

namespace rtgi::gl {

class GLFramebufferCache {
public:
    ~GLFramebufferCache();
    // The FBO for this target set. Returns 0
    // with `complete` false if GL reports the combination incomplete.
    GLuint get(const render::TargetSet& targets, bool* complete = nullptr);
    // Render-target and depth view ids come from different pools: say which this is.
    void forgetView(std::uint32_t handleId, bool depthView);
    std::size_t size() const { return fbos_.size(); }

private:
    using Key = std::array<std::uint32_t, render::kMaxRenderTargets + 1>;
    std::map<Key, GLuint> fbos_;
};

} // namespace rtgi::gl
