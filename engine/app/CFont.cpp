#include "app/CFont.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>

#include <ft2build.h>
#include FT_FREETYPE_H

#include "core/Error.h"
#include "core/ImageRows.h"
#include "render/CRenderContext.h"
#include "render/CShaderSource.h"
#include "slots.glsl"

namespace rtgi {
using namespace render;

namespace {
constexpr std::uint32_t kAtlasWidth = 256;
constexpr int kFirst = 32, kLast = 126;

struct FtLibrary {
    FT_Library lib = nullptr;
    FT_Face face = nullptr;
    ~FtLibrary() {
        if (face) FT_Done_Face(face);
        if (lib) FT_Done_FreeType(lib);
    }
};
} // namespace

CFont::CFont(CRenderDevice& device, const CResourceManager& resources, const std::string& file, unsigned pixelSize)
    : device_(device) {
    const auto path = resources.resolve(ResourceKind::Font, file);
    FtLibrary ft;
    if (FT_Init_FreeType(&ft.lib)) throw Error(path.string(), "FreeType does not initialise");
    if (FT_Error e = FT_New_Face(ft.lib, path.c_str(), 0, &ft.face))
        throw Error(path.string(), "FreeType cannot load the font (error " + std::to_string(e) + ")");
    if (FT_Set_Pixel_Sizes(ft.face, 0, std::clamp(pixelSize, 4u, 256u)))
        throw Error(path.string(), "font has no size " + std::to_string(pixelSize) + " px");
    lineHeight_ = float(ft.face->size->metrics.height >> 6);
    ascender_ = float(ft.face->size->metrics.ascender >> 6);

    // Rasterise every printable ASCII glyph, then shelf-pack them. The quads address atlas
    // row r at v = r / height, counting from v = 0, which the render interface samples at
    // the image's bottom row: the atlas goes up with its rows reversed.
    struct Bitmap { std::uint32_t w = 0, h = 0, x = 0, y = 0; std::vector<std::uint8_t> px; };
    std::vector<Bitmap> bitmaps(kLast - kFirst + 1);
    std::uint32_t penX = 4, penY = 0, shelf = 4;   // (0..3, 0..3): the solid block for panels
    for (int c = kFirst; c <= kLast; ++c) {
        if (FT_Load_Char(ft.face, FT_ULong(c), FT_LOAD_RENDER))
            throw Error(path.string(), "FreeType cannot render character " + std::to_string(c));
        const FT_GlyphSlot g = ft.face->glyph;
        Bitmap& b = bitmaps[std::size_t(c - kFirst)];
        b.w = g->bitmap.width;
        b.h = g->bitmap.rows;
        b.px.resize(std::size_t(b.w) * b.h);
        for (std::uint32_t y = 0; y < b.h; ++y)
            std::memcpy(b.px.data() + std::size_t(y) * b.w, g->bitmap.buffer + std::ptrdiff_t(y) * g->bitmap.pitch, b.w);
        if (penX + b.w + 1 > kAtlasWidth) penX = 0, penY += shelf + 1, shelf = 0;
        b.x = penX;
        b.y = penY;
        penX += b.w + 1;
        shelf = std::max(shelf, b.h);
        Glyph& out = glyphs_[c - kFirst];
        out.width = float(b.w);
        out.height = float(b.h);
        out.left = float(g->bitmap_left);
        out.top = float(g->bitmap_top);
        out.advance = float(g->advance.x >> 6);
    }
    atlasWidth_ = kAtlasWidth;
    atlasHeight_ = (penY + shelf + 4) & ~3u;
    std::vector<std::uint8_t> atlas(std::size_t(atlasWidth_) * atlasHeight_, 0);
    for (std::uint32_t y = 0; y < 4; ++y) std::memset(atlas.data() + std::size_t(y) * atlasWidth_, 255, 4);
    solidU_ = 2.0f / float(atlasWidth_);
    solidV_ = 2.0f / float(atlasHeight_);
    for (std::size_t i = 0; i < bitmaps.size(); ++i) {
        const Bitmap& b = bitmaps[i];
        for (std::uint32_t y = 0; y < b.h; ++y)
            std::memcpy(atlas.data() + std::size_t(b.y + y) * atlasWidth_ + b.x, b.px.data() + std::size_t(y) * b.w, b.w);
        Glyph& g = glyphs_[i];
        g.u0 = float(b.x) / float(atlasWidth_);
        g.v0 = float(b.y) / float(atlasHeight_);
        g.u1 = float(b.x + b.w) / float(atlasWidth_);
        g.v1 = float(b.y + b.h) / float(atlasHeight_);
    }

    atlas_ = device_.createTexture({.width = atlasWidth_, .height = atlasHeight_, .format = Format::R8,
                                    .initialData = flipRows(atlas, int(atlasWidth_), int(atlasHeight_)).data(),
                                    .label = "font.atlas"});
    atlasView_ = device_.createShaderResourceView({.texture = atlas_});
    sampler_ = device_.createSampler({.minFilter = Filter::Nearest, .magFilter = Filter::Nearest,
                                      .addressU = AddressMode::ClampToEdge, .addressV = AddressMode::ClampToEdge,
                                      .label = "font.sampler"});
    ProgramDesc pd = loadProgramSources(resources, "text.vert", "text.frag");
    pd.label = "text";
    program_ = device_.createProgram(pd);
    if (!program_) throw Error("text.vert + text.frag", "shader program failed to build (see the log)");
    PipelineDesc p{.program = program_, .label = "text"};
    p.layout.attributes[0] = {.format = VertexFormat::Float2, .location = 0, .offset = 0};
    p.layout.attributes[1] = {.format = VertexFormat::Float2, .location = 1, .offset = 8};
    p.layout.attributes[2] = {.format = VertexFormat::UByte4Norm, .location = 2, .offset = 16};
    p.layout.buffers[0] = {.stride = sizeof(Vertex)};
    p.raster.cull = CullMode::None;
    p.depth.test = Toggle::Off;
    p.depth.write = Toggle::Off;
    p.blend = {.enabled = true, .src = BlendFactor::SrcAlpha, .dst = BlendFactor::OneMinusSrcAlpha};
    pipeline_ = device_.createPipeline(p);
    constants_ = device_.createBuffer({.size = 16, .usage = BufferUsage::Dynamic, .bind = Bind::Uniform, .label = "text.constants"});
    if (!atlas_ || !atlasView_ || !pipeline_ || !constants_) throw Error(path.string(), "cannot create the font's GPU resources");
}

CFont::~CFont() {
    if (vertexBuffer_) device_.destroyBuffer(vertexBuffer_);
    if (constants_) device_.destroyBuffer(constants_);
    if (pipeline_) device_.destroyPipeline(pipeline_);
    if (program_) device_.destroyProgram(program_);
    if (sampler_) device_.destroySampler(sampler_);
    if (atlasView_) device_.destroyShaderResourceView(atlasView_);
    if (atlas_) device_.destroyTexture(atlas_);
}

const CFont::Glyph& CFont::glyph(char c) const {
    const int i = int(static_cast<unsigned char>(c));
    return glyphs_[(i >= kFirst && i <= kLast ? i : '?') - kFirst];
}

float CFont::measure(std::string_view text) const {
    float w = 0;
    for (char c : text) w += glyph(c).advance;
    return w;
}

void CFont::quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const glm::vec4& colour) {
    Vertex v{};
    for (int k = 0; k < 4; ++k) v.rgba[k] = std::uint8_t(std::lround(std::clamp(colour[k], 0.0f, 1.0f) * 255.0f));
    auto at = [&](float x, float y, float u, float t) {
        Vertex r = v;
        r.x = x, r.y = y, r.u = u, r.v = t;
        vertices_.push_back(r);
    };
    at(x0, y0, u0, v0), at(x1, y0, u1, v0), at(x1, y1, u1, v1);
    at(x0, y0, u0, v0), at(x1, y1, u1, v1), at(x0, y1, u0, v1);
}

float CFont::addText(float x, float y, std::string_view text, const glm::vec4& colour) {
    // Whole pixels: with nearest sampling each atlas texel lands on exactly one pixel.
    float pen = std::round(x);
    const float baseline = std::round(y) + ascender_;
    for (char c : text) {
        const Glyph& g = glyph(c);
        if (g.width > 0 && g.height > 0) {
            const float x0 = pen + g.left, y0 = baseline - g.top;
            quad(x0, y0, x0 + g.width, y0 + g.height, g.u0, g.v0, g.u1, g.v1, colour);
        }
        pen += g.advance;
    }
    return pen - std::round(x);
}

void CFont::addRect(float x, float y, float width, float height, const glm::vec4& colour) {
    quad(x, y, x + width, y + height, solidU_, solidV_, solidU_, solidV_, colour);
}

TextRect CFont::bounds() const {
    if (vertices_.empty()) return {};
    float x0 = vertices_[0].x, y0 = vertices_[0].y, x1 = x0, y1 = y0;
    for (const Vertex& v : vertices_) {
        x0 = std::min(x0, v.x), y0 = std::min(y0, v.y);
        x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
    }
    return {x0, y0, x1 - x0, y1 - y0};
}

void CFont::draw(CRenderContext& ctx, RenderTargetViewHandle target, std::uint32_t width, std::uint32_t height) {
    if (vertices_.empty()) return;
    const std::size_t bytes = vertices_.size() * sizeof(Vertex);
    if (bytes > capacity_) {
        if (vertexBuffer_) device_.destroyBuffer(vertexBuffer_);
        capacity_ = std::max<std::size_t>(bytes * 2, 64 * 1024);
        vertexBuffer_ = device_.createBuffer({.size = capacity_, .usage = BufferUsage::Stream, .bind = Bind::Vertex,
                                              .label = "text.vertices"});
    }
    const float screen[4] = {float(width), float(height), 0, 0};
    ctx.updateBuffer(constants_, screen, sizeof(screen));
    ctx.updateBuffer(vertexBuffer_, vertices_.data(), bytes);
    ctx.beginRenderPass({.colors = {{.view = target}}});
    ctx.setPipeline(pipeline_);
    ctx.setVertexBuffer(0, vertexBuffer_);
    ctx.setUniformBuffer(RTGI_BLOCK_TEXT, constants_);
    ctx.setShaderResource(RTGI_TEX_TEXT_ATLAS, atlasView_, sampler_);
    ctx.draw(std::uint32_t(vertices_.size()));
    ctx.endRenderPass();
    ctx.setShaderResource(RTGI_TEX_TEXT_ATLAS, {});
    vertices_.clear();
}

} // namespace rtgi
