// Reads the picture examples/minimal wrote and checks that it shows a lit scene with ambient
// occlusion: exit 0 when it does, 1 with the reason otherwise.
//     rtgi-minimal-check out.png
// The example's fixed camera (320x240) puts the box's front base edge at row 168 across
// columns 110..210. The lamp stands to the right (+x), so without occlusion the open floor
// on the far left of that row is darker than the floor in front of the box; with it, the
// floor against the box is the darker one.
#include <cmath>
#include <cstdio>
#include <exception>
#include <vector>

#include "app/ImageFile.h"

namespace {

struct Picture {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba;
    // Mean luminance (0..1) of the pixels [x0, x1) x [y0, y1), rows top first.
    double mean(int x0, int y0, int x1, int y1) const {
        double sum = 0;
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const std::uint8_t* p = &rgba[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4];
                sum += (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]) / 255.0;
            }
        return sum / double((x1 - x0) * (y1 - y0));
    }
};

int fail(const char* what, double a, double b) {
    std::fprintf(stderr, "FAIL: %s (%.3f against %.3f)\n", what, a, b);
    return 1;
}

} // namespace

int main(int argc, char** argv) try {
    if (argc != 2) return std::fprintf(stderr, "usage: rtgi-minimal-check PICTURE\n"), 2;
    Picture pic;
    rtgi::readImageRGBA8(argv[1], pic.width, pic.height, pic.rgba);
    if (pic.width != 320 || pic.height != 240) return fail("picture is not 320x240", pic.width, pic.height);

    const double whole = pic.mean(0, 0, 320, 240);
    double variance = 0;
    for (int y = 0; y < 240; ++y)
        for (int x = 0; x < 320; ++x) variance += std::pow(pic.mean(x, y, x + 1, y + 1) - whole, 2);
    const double spread = std::sqrt(variance / (320.0 * 240.0));
    const double sky = pic.mean(0, 0, 320, 20), boxTop = pic.mean(140, 72, 180, 80), boxFront = pic.mean(130, 110, 190, 150);
    const double againstBox = pic.mean(140, 170, 180, 174), openFloor = pic.mean(5, 170, 45, 174);
    std::printf("luminance: spread %.3f, sky %.3f, box top %.3f, box front %.3f, floor against the box %.3f, open floor %.3f\n",
                spread, sky, boxTop, boxFront, againstBox, openFloor);
    if (spread < 0.05) return fail("picture is nearly one colour: standard deviation of luminance", spread, 0.05);
    if (std::abs(boxTop - boxFront) < 0.03) return fail("box top and front are lit alike", boxTop, boxFront);
    if (againstBox > openFloor * 0.9) return fail("floor against the box is not darker than the open floor", againstBox, openFloor);
    std::printf("PASS: %s is shaded, with occlusion where the floor meets the box\n", argv[1]);
    return 0;
} catch (const std::exception& e) {
    std::fprintf(stderr, "FAIL: %s\n", e.what());
    return 1;
}
