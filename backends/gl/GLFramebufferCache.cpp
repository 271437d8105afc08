#include "gl/GLFramebufferCache.h"

#include <algorithm>

namespace rtgi::gl {

GLFramebufferCache::~GLFramebufferCache() {
    for (auto& [key, fbo] : fbos_) glDeleteFramebuffers(1, &fbo);
}

GLuint GLFramebufferCache::get(const render::TargetSet& t, bool* complete) {
    if (complete) *complete = true;
    Key key{};
    for (std::uint32_t i = 0; i < t.colorCount; ++i) key[i] = t.colors[i].handleId;
    key[render::kMaxRenderTargets] = t.hasDepth ? t.depth.handleId : 0;
    if (auto it = fbos_.find(key); it != fbos_.end()) return it->second;

    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    GLenum drawBuffers[render::kMaxRenderTargets];
    for (std::uint32_t i = 0; i < t.colorCount; ++i) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + i, GL_TEXTURE_2D,
                               GLuint(t.colors[i].texture.native), GLint(t.colors[i].firstMip));
        drawBuffers[i] = GL_COLOR_ATTACHMENT0 + i;
    }
    if (t.hasDepth) {
        const GLenum attachment =
            t.depth.texture.format == render::Format::Depth24Stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
        glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, GLuint(t.depth.texture.native), 0);
    }
    if (t.colorCount) glDrawBuffers(GLsizei(t.colorCount), drawBuffers);
    else glDrawBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glDeleteFramebuffers(1, &fbo);
        if (complete) *complete = false;
        return 0;
    }
    fbos_[key] = fbo;
    return fbo;
}

void GLFramebufferCache::forgetView(std::uint32_t handleId, bool depthView) {
    for (auto it = fbos_.begin(); it != fbos_.end();) {
        const auto& k = it->first;
        const bool uses = depthView ? k[render::kMaxRenderTargets] == handleId
                                    : std::find(k.begin(), k.end() - 1, handleId) != k.end() - 1;
        if (uses) {
            glDeleteFramebuffers(1, &it->second);
            it = fbos_.erase(it);
        } else {
            ++it;
        }
    }
}

} // namespace rtgi::gl
