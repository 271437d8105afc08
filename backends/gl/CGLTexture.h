#pragma once
// A GL 2D texture made from a render::TextureDesc (thesis 4.2.2's CGLTexture, minus the
// image decoding, which the engine does once through OpenImageIO for every backend).
//
// Storage is allocated per level with glTexImage2D so it needs only GL 3.3 core functions;
// GL_TEXTURE_MAX_LEVEL is set to the last level so a texture with one level is complete
// whatever the sampler's filter.
#include "gl/GLApi.h"
#include "render/IBackendDriver.h"

namespace rtgi::gl {

class CGLTexture {
public:
    static GLuint create(const render::TextureRecord& rec, const void* level0);
    static void upload(const render::TextureRecord& rec, std::uint32_t mip, const void* data);
    static void generateMips(const render::TextureRecord& rec);
};

} // namespace rtgi::gl
