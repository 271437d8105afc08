#pragma once
// Text drawn on the CPU into an RGB8 image with FreeType (the plot's labels; the engine's
// CFont draws through the GPU instead). Anti-aliased coverage blended over what is there.
//
//     TextRaster font("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", 14);
//     int w = font.measure("GPU ms");
//     font.draw(rgb, width, height, x, y, "GPU ms", {0, 0, 0});            // (x, y): top-left
//     font.draw(rgb, width, height, x, y, "dB", {0, 0, 0}, TextRaster::Up); // reads bottom to top
#include <array>
#include <cstdint>
#include <filesystem>
#include <string_view>
#include <vector>

namespace rtgi::tradeoff {

class TextRaster {
public:
    enum Direction { Right, Up };
    // Throws rtgi::Error naming the file when FreeType cannot load it.
    TextRaster(const std::filesystem::path& fontFile, unsigned pixelSize);
    ~TextRaster();
    TextRaster(const TextRaster&) = delete;
    TextRaster& operator=(const TextRaster&) = delete;

    int measure(std::string_view text) const;   // advance width in pixels
    int lineHeight() const { return lineHeight_; }
    // Draws `text` with its line box's top-left at (x, y) (Up: the box turned a quarter
    // left, its bottom-left at (x, y + width)). Returns the advance width.
    int draw(std::vector<std::uint8_t>& rgb, int width, int height, int x, int y, std::string_view text,
             std::array<std::uint8_t, 3> colour, Direction direction = Right) const;

private:
    struct Face;
    Face* face_;
    int lineHeight_ = 0, ascender_ = 0;
};

} // namespace rtgi::tradeoff
