#include "gl/CGLTexture.h"

#include <algorithm>

#include "gl/GLFormats.h"
#include "gl/GLRowOrder.h"

namespace rtgi::gl {

GLuint CGLTexture::create(const render::TextureRecord& rec, const void* level0) {
    const GLFormat f = glFormat(rec.format);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    std::vector<std::byte> bottomUp;
    if (level0) bottomUp = rowsReversed(level0, std::size_t(rec.width) * render::bytesPerTexel(rec.format), rec.height);
    std::uint32_t w = rec.width, h = rec.height;
    for (std::uint32_t level = 0; level < rec.mipLevels; ++level) {
        glTexImage2D(GL_TEXTURE_2D, GLint(level), GLint(f.internal), GLsizei(w), GLsizei(h), 0, f.format, f.type,
                     level == 0 && level0 ? bottomUp.data() : nullptr);
        w = std::max(1u, w / 2);
        h = std::max(1u, h / 2);
    }
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(rec.mipLevels - 1));
    // Sampler objects override these; they matter only for texelFetch-free default use.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, rec.mipLevels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, 0);
    return t;
}

void CGLTexture::upload(const render::TextureRecord& rec, std::uint32_t mip, const void* data) {
    const GLFormat f = glFormat(rec.format);
    const GLsizei w = GLsizei(std::max(1u, rec.width >> mip)), h = GLsizei(std::max(1u, rec.height >> mip));
    glBindTexture(GL_TEXTURE_2D, GLuint(rec.native));
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const std::vector<std::byte> bottomUp = rowsReversed(data, std::size_t(w) * render::bytesPerTexel(rec.format), std::size_t(h));
    glTexSubImage2D(GL_TEXTURE_2D, GLint(mip), 0, 0, w, h, f.format, f.type, bottomUp.data());
    glBindTexture(GL_TEXTURE_2D, 0);
}

void CGLTexture::generateMips(const render::TextureRecord& rec) {
    glBindTexture(GL_TEXTURE_2D, GLuint(rec.native));
    glGenerateMipmap(GL_TEXTURE_2D);
    glBindTexture(GL_TEXTURE_2D, 0);
}

} // namespace rtgi::gl
