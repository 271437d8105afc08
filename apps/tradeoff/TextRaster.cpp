#include "TextRaster.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include "core/Error.h"

namespace rtgi::tradeoff {

struct TextRaster::Face {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
};

TextRaster::TextRaster(const std::filesystem::path& fontFile, unsigned pixelSize) : face_(new Face) {
    if (FT_Init_FreeType(&face_->library) != 0) {
        delete face_;
        throw Error(fontFile.string(), "FreeType does not start");
    }
    if (FT_New_Face(face_->library, fontFile.string().c_str(), 0, &face_->face) != 0 ||
        FT_Set_Pixel_Sizes(face_->face, 0, pixelSize) != 0) {
        FT_Done_FreeType(face_->library);
        delete face_;
        throw Error(fontFile.string(), "not a font FreeType can load");
    }
    lineHeight_ = int(face_->face->size->metrics.height >> 6);
    ascender_ = int(face_->face->size->metrics.ascender >> 6);
}

TextRaster::~TextRaster() {
    FT_Done_Face(face_->face);
    FT_Done_FreeType(face_->library);
    delete face_;
}

int TextRaster::measure(std::string_view text) const {
    int w = 0;
    for (char c : text)
        if (FT_Load_Char(face_->face, FT_ULong(static_cast<unsigned char>(c)), FT_LOAD_DEFAULT) == 0) w += int(face_->face->glyph->advance.x >> 6);
    return w;
}

int TextRaster::draw(std::vector<std::uint8_t>& rgb, int width, int height, int x, int y, std::string_view text,
                     std::array<std::uint8_t, 3> colour, Direction direction) const {
    const int total = measure(text);
    int pen = 0;
    for (char c : text) {
        if (FT_Load_Char(face_->face, FT_ULong(static_cast<unsigned char>(c)), FT_LOAD_RENDER) != 0) continue;
        const FT_GlyphSlot g = face_->face->glyph;
        const FT_Bitmap& b = g->bitmap;
        for (unsigned r = 0; r < b.rows; ++r)
            for (unsigned col = 0; col < b.width; ++col) {
                const int a = b.buffer[r * unsigned(b.pitch) + col];
                if (a == 0) continue;
                // Glyph pixel in the line box: u along the text, v down from the box's top.
                const int u = pen + g->bitmap_left + int(col), v = ascender_ - g->bitmap_top + int(r);
                const int px = direction == Right ? x + u : x + v, py = direction == Right ? y + v : y + total - u;
                if (px < 0 || py < 0 || px >= width || py >= height) continue;
                std::uint8_t* p = &rgb[(std::size_t(py) * std::size_t(width) + std::size_t(px)) * 3];
                for (int k = 0; k < 3; ++k) p[k] = std::uint8_t((p[k] * (255 - a) + colour[std::size_t(k)] * a) / 255);
            }
        pen += int(g->advance.x >> 6);
    }
    return total;
}

} // namespace rtgi::tradeoff
