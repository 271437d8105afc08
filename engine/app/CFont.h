#pragma once
// CFont (thesis 4.2.2: "can put characters to the screen. Freetype library is used").
//
// A font file (found through CResourceManager's font folders) is rasterised once with
// FreeType into a glyph atlas, an R8 texture made through the render device; text is
// queued as textured quads and drawn in one call with alpha blending, on top of whatever
// the target holds. Written against the backend interface only (no GL here).
//
//     CFont font(device, resources, "DejaVuSans.ttf", 14);
//     font.addRect(4, 4, 300, 40, {0, 0, 0, 0.6f});              // a panel behind the text
//     float w = font.addText(8, 8, "fps 60.0", {1, 1, 1, 1});     // pixels, top-left origin
//     font.draw(ctx, frameRtv, width, height);                     // draws and empties the queue
//
// Characters outside printable ASCII draw as '?'.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "core/CResourceManager.h"
#include "render/CRenderDevice.h"

namespace rtgi {

struct TextRect {
    float x = 0, y = 0, width = 0, height = 0;
};

class CFont {
public:
    CFont(render::CRenderDevice& device, const CResourceManager& resources, const std::string& file = "DejaVuSans.ttf",
          unsigned pixelSize = 14);
    ~CFont();
    CFont(const CFont&) = delete;
    CFont& operator=(const CFont&) = delete;

    float lineHeight() const { return lineHeight_; }
    float ascender() const { return ascender_; }
    float measure(std::string_view text) const;   // advance width in pixels

    // (x, y): the top-left of the line box. Returns the advance width.
    float addText(float x, float y, std::string_view text, const glm::vec4& colour);
    void addRect(float x, float y, float width, float height, const glm::vec4& colour);
    // The union of everything queued since the last draw (tests and --print-overlay-box).
    TextRect bounds() const;
    bool empty() const { return vertices_.empty(); }

    void draw(render::CRenderContext& ctx, render::RenderTargetViewHandle target, std::uint32_t width,
              std::uint32_t height);

    std::uint32_t atlasWidth() const { return atlasWidth_; }
    std::uint32_t atlasHeight() const { return atlasHeight_; }

private:
    struct Glyph {
        float u0 = 0, v0 = 0, u1 = 0, v1 = 0;
        float width = 0, height = 0, left = 0, top = 0, advance = 0;
    };
    struct Vertex {
        float x, y, u, v;
        std::uint8_t rgba[4];
    };
    void quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1, const glm::vec4& colour);
    const Glyph& glyph(char c) const;

    render::CRenderDevice& device_;
    Glyph glyphs_[95];           // ' ' .. '~'
    float solidU_ = 0, solidV_ = 0;
    float lineHeight_ = 0, ascender_ = 0;
    std::uint32_t atlasWidth_ = 0, atlasHeight_ = 0;
    std::vector<Vertex> vertices_;
    std::size_t capacity_ = 0;
    render::TextureHandle atlas_;
    render::ShaderResourceViewHandle atlasView_;
    render::SamplerHandle sampler_;
    render::ProgramHandle program_;
    render::PipelineHandle pipeline_;
    render::BufferHandle vertexBuffer_, constants_;
};

} // namespace rtgi
