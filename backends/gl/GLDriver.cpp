#include "gl/GLDriver.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "gl/CGLSLProgram.h"
#include "gl/CGLTexture.h"
#include "gl/GLFormats.h"
#include "gl/GLRowOrder.h"

namespace rtgi::gl {
using namespace render;

namespace {

const char* errorName(GLenum e) {
    switch (e) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "GL error";
    }
}

GLenum bufferTarget(std::uint32_t bind) {
    if (bind & Bind::Index) return GL_ELEMENT_ARRAY_BUFFER;
    if (bind & Bind::Uniform) return GL_UNIFORM_BUFFER;
    return GL_ARRAY_BUFFER;
}

// Binds each non-empty range of `bound` to its slot of the indexed `target` (uniform or
// storage buffers), skipping the slots `last` says hold that range already.
template <std::size_t N>
void bindRanges(GLenum target, const BoundBuffer (&bound)[N], BoundBuffer (&last)[N]) {
    for (std::uint32_t slot = 0; slot < N; ++slot) {
        const BoundBuffer& b = bound[slot];
        if (!b.native) continue;
        if (last[slot].native == b.native && last[slot].offset == b.offset && last[slot].size == b.size) continue;
        glBindBufferRange(target, slot, GLuint(b.native), GLintptr(b.offset), GLsizeiptr(b.size));
        last[slot] = b;
    }
}

render::NativeId nextPipelineId() {
    static render::NativeId id = 0;
    return ++id;
}

} // namespace

GLDriver::GLDriver(const GLDriverOptions& options) : options_(options) {
    info_.backend = "gl";
    info_.renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    info_.version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    GLint maxSize = 0, maxDraw = 0, maxColor = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    glGetIntegerv(GL_MAX_DRAW_BUFFERS, &maxDraw);
    glGetIntegerv(GL_MAX_COLOR_ATTACHMENTS, &maxColor);
    info_.limits.maxTextureSize = std::uint32_t(std::max(maxSize, 1));
    info_.limits.maxRenderTargets = std::uint32_t(std::clamp(std::min(maxDraw, maxColor), 1, int(kMaxRenderTargets)));
    info_.timerQueries = true;   // ARB_timer_query is core in GL 3.3
    GLint64 storageRange = 0;
    GLint storageAlignment = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &storageRange);
    glGetIntegerv(GL_SHADER_STORAGE_BUFFER_OFFSET_ALIGNMENT, &storageAlignment);
    info_.limits.maxStorageBufferRange = std::uint64_t(std::max<GLint64>(storageRange, 0));
    info_.limits.storageBufferOffsetAlignment = std::uint32_t(std::max(storageAlignment, 1));
    for (GLuint i = 0; i < 3; ++i) {
        GLint groups = 0;
        glGetIntegeri_v(GL_MAX_COMPUTE_WORK_GROUP_COUNT, i, &groups);
        info_.limits.maxComputeWorkGroups[i] = std::uint32_t(std::max(groups, 0));
    }

    // Core profiles draw nothing without a vertex array object; one serves every draw.
    glGenVertexArrays(1, &vao_);
    glBindVertexArray(vao_);
    glGenSamplers(1, &defaultSampler_);
    glSamplerParameteri(defaultSampler_, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(defaultSampler_, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glSamplerParameteri(defaultSampler_, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glSamplerParameteri(defaultSampler_, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    // Seamless sampling state that every pass wants and no pass changes.
    glEnable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
    glDisable(GL_DITHER);
}

GLDriver::~GLDriver() {
    releaseOffscreenSwapChain();
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao_);
    glDeleteSamplers(1, &defaultSampler_);
}

std::string GLDriver::takeError() {
    std::string e = std::move(pendingError_);
    pendingError_.clear();
    if (!options_.checkErrors) return e;
    for (GLenum g = glGetError(); g != GL_NO_ERROR; g = glGetError())
        if (e.empty()) e = errorName(g);
    return e;
}

// ---- resources -----------------------------------------------------------------------

NativeId GLDriver::createBuffer(const BufferDesc& desc) {
    GLuint b = 0;
    glGenBuffers(1, &b);
    const GLenum target = bufferTarget(desc.bind);
    const GLenum usage = desc.usage == BufferUsage::Default   ? GL_STATIC_DRAW
                         : desc.usage == BufferUsage::Dynamic ? GL_DYNAMIC_DRAW
                                                              : GL_STREAM_DRAW;
    // Element buffers bind to the VAO: create through GL_COPY_WRITE_BUFFER to leave it alone.
    (void)target;
    glBindBuffer(GL_COPY_WRITE_BUFFER, b);
    glBufferData(GL_COPY_WRITE_BUFFER, GLsizeiptr(desc.size), desc.initialData, usage);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
    return b;
}

void GLDriver::destroyBuffer(NativeId buffer) {
    GLuint b = GLuint(buffer);
    glDeleteBuffers(1, &b);
    // GL unbinds a deleted buffer from the VAO; our shadow must agree.
    for (auto& v : lastVertex_)
        if (v.buffer == buffer) v = {};
    if (lastIndexBuffer_ == buffer) lastIndexBuffer_ = 0;
    for (auto& u : lastUniform_)
        if (u.native == buffer) u = {};
    for (auto& u : lastStorage_)
        if (u.native == buffer) u = {};
    lastVertexPipeline_ = 0;
}

void GLDriver::updateBuffer(NativeId buffer, std::size_t offset, const void* data, std::size_t size) {
    syncStorageWrites();
    glBindBuffer(GL_COPY_WRITE_BUFFER, GLuint(buffer));
    glBufferSubData(GL_COPY_WRITE_BUFFER, GLintptr(offset), GLsizeiptr(size), data);
    glBindBuffer(GL_COPY_WRITE_BUFFER, 0);
}

NativeId GLDriver::createTexture(const TextureDesc& desc, const TextureRecord& rec) {
    for (auto& t : lastTexture_) t = 0;   // create binds GL_TEXTURE_2D on the active unit
    return CGLTexture::create(rec, desc.initialData);
}

void GLDriver::destroyTexture(NativeId texture) {
    GLuint t = GLuint(texture);
    glDeleteTextures(1, &t);
    for (auto& s : lastTexture_)
        if (s == texture) s = 0;
}

void GLDriver::updateTexture(const TextureRecord& texture, std::uint32_t mip, const void* data) {
    for (auto& t : lastTexture_) t = 0;
    CGLTexture::upload(texture, mip, data);
}

void GLDriver::generateMips(const TextureRecord& texture) {
    for (auto& t : lastTexture_) t = 0;
    CGLTexture::generateMips(texture);
}

// GL binds textures, not views: a view's native id is its texture's name. (GL 4.3's
// texture views would give shader-resource views their own mip range; passes that read
// one level use textureLod/texelFetch, so the 3.3 path needs none.)
NativeId GLDriver::createView(ViewKind, const ViewRecord& view) { return view.texture.native; }

void GLDriver::destroyView(ViewKind kind, const ViewRecord& view) {
    if (kind != ViewKind::ShaderResource) fbos_.forgetView(view.handleId, kind == ViewKind::DepthStencil);
}

NativeId GLDriver::createSampler(const SamplerDesc& d) {
    GLuint s = 0;
    glGenSamplers(1, &s);
    const bool linear = d.minFilter == Filter::Linear;
    GLenum minFilter = linear ? GL_LINEAR : GL_NEAREST;
    if (d.mipFilter == MipFilter::Nearest) minFilter = linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    if (d.mipFilter == MipFilter::Linear) minFilter = linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    glSamplerParameteri(s, GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glSamplerParameteri(s, GL_TEXTURE_MAG_FILTER, d.magFilter == Filter::Linear ? GL_LINEAR : GL_NEAREST);
    glSamplerParameteri(s, GL_TEXTURE_WRAP_S, GLint(glAddress(d.addressU)));
    glSamplerParameteri(s, GL_TEXTURE_WRAP_T, GLint(glAddress(d.addressV)));
    glSamplerParameterfv(s, GL_TEXTURE_BORDER_COLOR, d.borderColor.data());
    if (d.maxAnisotropy > 1 && GLEW_EXT_texture_filter_anisotropic)
        glSamplerParameterf(s, GL_TEXTURE_MAX_ANISOTROPY_EXT, float(d.maxAnisotropy));
    return s;
}

void GLDriver::destroySampler(NativeId sampler) {
    GLuint s = GLuint(sampler);
    glDeleteSamplers(1, &s);
    for (auto& x : lastSampler_)
        if (x == sampler) x = 0;
}

NativeId GLDriver::createProgram(const ProgramDesc& desc, std::string& errorLog) {
    CGLSLProgram program(desc);
    errorLog = program.errors();
    lastProgram_ = 0;
    return program.release();
}

void GLDriver::destroyProgram(NativeId program) {
    if (lastProgram_ == GLuint(program)) useProgram(0);
    glDeleteProgram(GLuint(program));
}

void GLDriver::useProgram(GLuint program) {
    if (lastProgram_ == program) return;
    glUseProgram(program);
    lastProgram_ = program;
}

// Pipeline state is applied from its description at draw time; the id only lets the
// shadow state see that the pipeline did not change.
NativeId GLDriver::createPipeline(const PipelineDesc&, NativeId) { return nextPipelineId(); }
void GLDriver::destroyPipeline(NativeId pipeline) {
    if (lastPipeline_ == pipeline) lastPipeline_ = 0;
    if (lastVertexPipeline_ == pipeline) lastVertexPipeline_ = 0;
}

// A compute pipeline is its program: GL keeps no other compute state.
NativeId GLDriver::createComputePipeline(const ComputePipelineDesc&, NativeId program) { return program; }
void GLDriver::destroyComputePipeline(NativeId) {}

// A timer is a pair of GL_TIMESTAMP queries (start in the low 32 bits of the id, end in
// the high): llvmpipe returns nonsense for GL_TIME_ELAPSED (about 9e11 ns for one draw,
// measured on Mesa 22.3), while its timestamps are sound; pairs also allow nesting.
NativeId GLDriver::createTimerQuery() {
    GLuint q[2] = {0, 0};
    glGenQueries(2, q);
    return NativeId(q[0]) | NativeId(q[1]) << 32;
}

void GLDriver::destroyTimerQuery(NativeId query) {
    GLuint q[2] = {GLuint(query & 0xFFFFFFFFu), GLuint(query >> 32)};
    glDeleteQueries(2, q);
}

// ---- frames and passes ---------------------------------------------------------------

SwapChainRecord GLDriver::swapChain() {
    return {std::uint32_t(std::max(options_.context->width(), 0)), std::uint32_t(std::max(options_.context->height(), 0))};
}

// A window's swap chain is GL's default framebuffer. A headless context has none worth
// drawing into, so its swap chain is an RGBA8 texture of the surface's size in an FBO of
// its own, made on first use.
GLuint GLDriver::swapChainFbo() {
    if (options_.context->window()) return 0;
    const SwapChainRecord size = swapChain();
    if (offscreen_.fbo && offscreen_.width == size.width && offscreen_.height == size.height) return offscreen_.fbo;
    releaseOffscreenSwapChain();
    for (auto& t : lastTexture_) t = 0;   // texture creation binds GL_TEXTURE_2D
    TextureRecord rec{.width = std::max(size.width, 1u), .height = std::max(size.height, 1u), .format = Format::RGBA8};
    offscreen_.texture = CGLTexture::create(rec, nullptr);
    rec.native = offscreen_.texture;
    offscreen_.fbo = singleTextureFbo(rec, 0);
    offscreen_.width = size.width;
    offscreen_.height = size.height;
    glBindFramebuffer(GL_FRAMEBUFFER, currentFbo_);
    return offscreen_.fbo;
}

void GLDriver::releaseOffscreenSwapChain() {
    if (offscreen_.fbo) glDeleteFramebuffers(1, &offscreen_.fbo);
    if (offscreen_.texture) glDeleteTextures(1, &offscreen_.texture);
    for (auto& t : lastTexture_)
        if (t == offscreen_.texture) t = 0;
    offscreen_ = {};
}

void GLDriver::beginFrame() {}

void GLDriver::present() { options_.context->swapBuffers(); }

void GLDriver::beginRenderPass(const RenderPassRecord& p) {
    GLuint fbo = 0;
    if (p.swapChain) {
        fbo = swapChainFbo();
    } else {
        bool complete = true;
        fbo = fbos_.get(p.targets, &complete);
        if (!complete) pendingError_ = "framebuffer incomplete for the pass's attachments";
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    currentFbo_ = fbo;
    pass_ = p;
    viewport_ = {0, 0, p.targets.width, p.targets.height, 0, 1};
    glViewport(0, 0, GLsizei(p.targets.width), GLsizei(p.targets.height));
    glDepthRange(0.0, 1.0);

    const std::uint32_t colors = p.swapChain ? 1 : p.targets.colorCount;
    for (std::uint32_t i = 0; i < colors; ++i) {
        if (p.colors[i].load != LoadAction::Clear) continue;
        const ClearColor& c = p.colors[i].clear;
        const float rgba[4] = {c.r, c.g, c.b, c.a};
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        invalidateShadow();
        glClearBufferfv(GL_COLOR, GLint(i), rgba);
    }
    if (p.targets.hasDepth && p.depthLoad == LoadAction::Clear) {
        glDepthMask(GL_TRUE);
        glStencilMask(0xFF);
        invalidateShadow();
        const float depth = p.clearDepth;
        if (p.targets.depth.texture.format == Format::Depth24Stencil8)
            glClearBufferfi(GL_DEPTH_STENCIL, 0, depth, p.clearStencil);
        else glClearBufferfv(GL_DEPTH, 0, &depth);
    }
    // LoadAction::DontCare keeps the old contents, which is one of the values "undefined" allows.
}

void GLDriver::endRenderPass() {
    // StoreAction::DontCare lets a tiler skip writing the attachment back (GL 4.3's
    // glInvalidateFramebuffer); on older GL the contents simply stay.
    if (!pass_.swapChain && currentFbo_ != 0 && glInvalidateFramebuffer) {
        GLenum discard[kMaxRenderTargets + 1];
        GLsizei n = 0;
        for (std::uint32_t i = 0; i < pass_.targets.colorCount; ++i)
            if (pass_.colors[i].store == StoreAction::DontCare) discard[n++] = GL_COLOR_ATTACHMENT0 + i;
        if (pass_.targets.hasDepth && pass_.depthStore == StoreAction::DontCare)
            discard[n++] = pass_.targets.depth.texture.format == Format::Depth24Stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT
                                                                                        : GL_DEPTH_ATTACHMENT;
        if (n) glInvalidateFramebuffer(GL_FRAMEBUFFER, n, discard);
    }
    pass_ = {};
}

void GLDriver::setViewport(const Viewport& v) {
    viewport_ = v;
    glViewport(v.x, v.y, GLsizei(v.width), GLsizei(v.height));
    glDepthRange(v.minDepth, v.maxDepth);
}

void GLDriver::invalidateShadow() { lastPipeline_ = 0; }

// ---- drawing -------------------------------------------------------------------------

void GLDriver::applyPipeline(const DrawState& s) {
    useProgram(GLuint(s.program));
    if (lastPipeline_ == s.pipeline) return;
    lastPipeline_ = s.pipeline;
    const PipelineDesc& p = *s.pipelineDesc;

    if (p.raster.cull == CullMode::None) glDisable(GL_CULL_FACE);
    else {
        glEnable(GL_CULL_FACE);
        glCullFace(p.raster.cull == CullMode::Front ? GL_FRONT : GL_BACK);
    }
    glFrontFace(p.raster.frontClockwise ? GL_CW : GL_CCW);
    glPolygonMode(GL_FRONT_AND_BACK, p.raster.wireframe ? GL_LINE : GL_FILL);
    if (p.raster.depthBias != 0 || p.raster.slopeScaledDepthBias != 0) {
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(p.raster.slopeScaledDepthBias, p.raster.depthBias);
    } else {
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    if (p.depth.test == Toggle::Off) glDisable(GL_DEPTH_TEST);
    else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(glCompare(p.depth.compare));
    }
    glDepthMask(p.depth.write == Toggle::Off ? GL_FALSE : GL_TRUE);
    if (p.blend.enabled) {
        glEnable(GL_BLEND);
        glBlendFunc(glBlend(p.blend.src), glBlend(p.blend.dst));
    } else {
        glDisable(GL_BLEND);
    }
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

void GLDriver::applyVertexInput(const DrawState& s, std::uint32_t firstInstance) {
    const VertexLayout& layout = s.pipelineDesc->layout;
    bool same = lastVertexPipeline_ == s.pipeline;
    for (std::uint32_t b = 0; b < kMaxVertexBuffers && same; ++b)
        same = lastVertex_[b].buffer == s.vertexBuffers[b].native && lastVertex_[b].offset == s.vertexBuffers[b].offset &&
               lastVertex_[b].firstInstance == firstInstance;
    if (same) return;
    std::uint32_t enabled = 0;
    for (const auto& a : layout.attributes) {
        if (a.format == VertexFormat::None) continue;
        const auto& bl = layout.buffers[a.buffer];
        const GLVertexFormat f = glVertexFormat(a.format);
        // GL 3.3 has no base instance for attributes: start instance data at firstInstance.
        const std::size_t offset = s.vertexBuffers[a.buffer].offset + a.offset +
                                   (bl.perInstance ? std::size_t(firstInstance) * bl.stride : 0);
        glBindBuffer(GL_ARRAY_BUFFER, GLuint(s.vertexBuffers[a.buffer].native));
        const void* pointer = reinterpret_cast<const void*>(offset);
        if (f.integer) glVertexAttribIPointer(a.location, f.components, f.type, GLsizei(bl.stride), pointer);
        else glVertexAttribPointer(a.location, f.components, f.type, f.normalized, GLsizei(bl.stride), pointer);
        glVertexAttribDivisor(a.location, bl.perInstance ? 1 : 0);
        enabled |= 1u << a.location;
    }
    for (std::uint32_t loc = 0; loc < 32; ++loc) {
        const bool want = enabled & (1u << loc), have = enabledAttributes_ & (1u << loc);
        if (want && !have) glEnableVertexAttribArray(loc);
        if (!want && have) glDisableVertexAttribArray(loc);
    }
    enabledAttributes_ = enabled;
    lastVertexPipeline_ = s.pipeline;
    for (std::uint32_t b = 0; b < kMaxVertexBuffers; ++b)
        lastVertex_[b] = {s.vertexBuffers[b].native, s.vertexBuffers[b].offset, firstInstance};
}

void GLDriver::syncStorageWrites() {
    if (!storageWritesPending_) return;
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    storageWritesPending_ = false;
}

void GLDriver::applyResources(const ShaderBindings& s) {
    bindRanges(GL_SHADER_STORAGE_BUFFER, s.storageBuffers, lastStorage_);
    bindRanges(GL_UNIFORM_BUFFER, s.uniformBuffers, lastUniform_);
    for (std::uint32_t t = 0; t < kMaxTextureSlots; ++t) {
        const BoundTexture& bt = s.textures[t];
        const NativeId sampler = bt.sampler ? bt.sampler : defaultSampler_;
        if (bt.view && lastTexture_[t] != bt.view) {
            glActiveTexture(GL_TEXTURE0 + t);
            glBindTexture(GL_TEXTURE_2D, GLuint(bt.view));
            lastTexture_[t] = bt.view;
        }
        if (bt.view && lastSampler_[t] != sampler) {
            glBindSampler(t, GLuint(sampler));
            lastSampler_[t] = sampler;
        }
    }
}

void GLDriver::draw(const DrawState& s, const DrawCall& c) {
    syncStorageWrites();
    applyPipeline(s);
    applyVertexInput(s, c.firstInstance);
    applyResources(s.bindings);
    const GLenum mode = glTopology(s.pipelineDesc->topology);
    if (c.indexed) {
        if (lastIndexBuffer_ != s.indexBuffer.native) {
            glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, GLuint(s.indexBuffer.native));
            lastIndexBuffer_ = s.indexBuffer.native;
        }
        const bool u16 = s.indexType == IndexType::UInt16;
        const std::size_t offset = s.indexBuffer.offset + std::size_t(c.first) * (u16 ? 2 : 4);
        glDrawElementsInstancedBaseVertex(mode, GLsizei(c.count), u16 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT,
                                          reinterpret_cast<const void*>(offset), GLsizei(c.instanceCount), c.baseVertex);
    } else {
        glDrawArraysInstanced(mode, GLint(c.first), GLsizei(c.count), GLsizei(c.instanceCount));
    }
    storageWritesPending_ = s.bindings.anyStorage();
}

void GLDriver::dispatch(const DispatchState& s, const std::uint32_t groups[3]) {
    syncStorageWrites();
    useProgram(GLuint(s.program));
    applyResources(s.bindings);
    glDispatchCompute(groups[0], groups[1], groups[2]);
    storageWritesPending_ = s.bindings.anyStorage();
}

// ---- copies and readback -------------------------------------------------------------

GLuint GLDriver::singleTextureFbo(const TextureRecord& t, std::uint32_t mip) {
    GLuint fbo = 0;
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    GLenum attachment = GL_COLOR_ATTACHMENT0;
    if (isDepthFormat(t.format))
        attachment = t.format == Format::Depth24Stencil8 ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
    glFramebufferTexture2D(GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D, GLuint(t.native), GLint(mip));
    if (attachment == GL_COLOR_ATTACHMENT0) {
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glDrawBuffer(GL_COLOR_ATTACHMENT0);
    } else {
        glReadBuffer(GL_NONE);
        glDrawBuffer(GL_NONE);
    }
    return fbo;
}

void GLDriver::copyTexture(const TextureRecord& dst, const TextureRecord& src) {
    syncStorageWrites();
    GLuint read = singleTextureFbo(src, 0), drawFbo = singleTextureFbo(dst, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, drawFbo);
    const GLbitfield mask = isDepthFormat(src.format) ? GL_DEPTH_BUFFER_BIT : GL_COLOR_BUFFER_BIT;
    glBlitFramebuffer(0, 0, GLint(src.width), GLint(src.height), 0, 0, GLint(dst.width), GLint(dst.height), mask,
                      GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, currentFbo_);
    glDeleteFramebuffers(1, &read);
    glDeleteFramebuffers(1, &drawFbo);
}

bool GLDriver::readPixels(const TextureRecord& t, std::uint32_t mip, const Rect& r, ReadFormat format, void* out) {
    syncStorageWrites();
    GLuint fbo = singleTextureFbo(t, mip);
    const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
    if (complete) {
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        GLenum fmt = GL_RGBA, type = GL_UNSIGNED_BYTE;
        if (format == ReadFormat::RGBA32F) type = GL_FLOAT;
        if (format == ReadFormat::R32F) {
            fmt = isDepthFormat(t.format) ? GL_DEPTH_COMPONENT : GL_RED;
            type = GL_FLOAT;
        }
        const std::uint32_t levelHeight = std::max(1u, t.height >> mip);
        glReadPixels(GLint(r.x), GLint(levelHeight - r.y - r.height), GLsizei(r.width), GLsizei(r.height), fmt, type, out);
        reverseRows(out, std::size_t(r.width) * bytesPerPixel(format), r.height);
    }
    glBindFramebuffer(GL_FRAMEBUFFER, currentFbo_);
    glDeleteFramebuffers(1, &fbo);
    return complete;
}

bool GLDriver::readBuffer(NativeId buffer, std::size_t offset, std::size_t size, void* out) {
    syncStorageWrites();
    glBindBuffer(GL_COPY_READ_BUFFER, GLuint(buffer));
    glGetBufferSubData(GL_COPY_READ_BUFFER, GLintptr(offset), GLsizeiptr(size), out);
    glBindBuffer(GL_COPY_READ_BUFFER, 0);
    return true;
}

bool GLDriver::readSwapChain(void* out) {
    syncStorageWrites();
    const GLuint fbo = swapChainFbo();
    const SwapChainRecord size = swapChain();
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, GLsizei(size.width), GLsizei(size.height), GL_RGBA, GL_UNSIGNED_BYTE, out);
    glBindFramebuffer(GL_FRAMEBUFFER, currentFbo_);
    reverseRows(out, std::size_t(size.width) * 4, size.height);
    return true;
}

void GLDriver::blitToSwapChain(const TextureRecord& t) {
    syncStorageWrites();
    const GLuint target = swapChainFbo();
    const SwapChainRecord size = swapChain();
    GLuint read = singleTextureFbo(t, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    glBlitFramebuffer(0, 0, GLint(t.width), GLint(t.height), 0, 0, GLint(size.width), GLint(size.height),
                      GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, currentFbo_);
    glDeleteFramebuffers(1, &read);
}

// ---- timing --------------------------------------------------------------------------

void GLDriver::beginTimer(NativeId query) { glQueryCounter(GLuint(query & 0xFFFFFFFFu), GL_TIMESTAMP); }
void GLDriver::endTimer(NativeId query) { glQueryCounter(GLuint(query >> 32), GL_TIMESTAMP); }

std::optional<std::uint64_t> GLDriver::timerResultNs(NativeId query, bool wait) {
    const GLuint start = GLuint(query & 0xFFFFFFFFu), end = GLuint(query >> 32);
    if (!wait) {
        GLint available = 0;
        glGetQueryObjectiv(end, GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) return std::nullopt;
    }
    GLuint64 t0 = 0, t1 = 0;
    glGetQueryObjectui64v(start, GL_QUERY_RESULT, &t0);
    glGetQueryObjectui64v(end, GL_QUERY_RESULT, &t1);
    return std::uint64_t(t1 > t0 ? t1 - t0 : 0);
}

void GLDriver::finish() { glFinish(); }

} // namespace rtgi::gl
