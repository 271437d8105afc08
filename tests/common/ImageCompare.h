#pragma once
// Golden-image comparison for render tests.
//
//     rtgi::test::Image img = readBack(...);                    // RGBA8, rows top to bottom
//     auto r = rtgi::test::compareToGolden(img, rtgi::test::goldenPath("ao/sponza.png"),
//                                          rtgi::test::outputDir("AoTest.Sponza"), {});
//     EXPECT_TRUE(r.pass) << r.message;
//
// A pixel fails when any channel differs by more than Tolerance::maxChannelDiff; the image
// passes when at most maxFailingFraction of its pixels fail. On failure the expected,
// actual and diff images are written to failureDir as <name>-expected.png, -actual.png
// and -diff.png, <name> being the golden's file name without extension.
//
// RTGI_UPDATE_GOLDEN=1 turns every comparison into an approval: the actual image is
// written as the golden and the comparison passes (and says so). See tests/golden/README.md.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace rtgi::test {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;                 // RGBA8 throughout; loadPng converts to 4
    std::vector<std::uint8_t> pixels; // width * height * channels bytes, rows top to bottom

    Image() = default;
    Image(int w, int h, int c = 4)
        : width(w), height(h), channels(c),
          pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c)) {}
    std::uint8_t* at(int x, int y) { return &pixels[(static_cast<std::size_t>(y) * width + x) * channels]; }
    const std::uint8_t* at(int x, int y) const { return &pixels[(static_cast<std::size_t>(y) * width + x) * channels]; }
};

// Reads a PNG (or anything OpenImageIO reads) as RGBA8: grey becomes RGB, a missing alpha
// becomes 255. Returns false, leaving `out` alone, when the file cannot be read.
bool loadPng(const std::filesystem::path& path, Image& out);

// Writes RGBA8 (or 1..4 channel) pixels as PNG, creating the folder; throws
// std::runtime_error when it cannot.
void savePng(const std::filesystem::path& path, const Image& image);

struct Tolerance {
    int maxChannelDiff = 2;            // a channel may differ this much and the pixel passes
    double maxFailingFraction = 0.001; // this fraction of pixels may fail and the image passes
};

struct CompareResult {
    bool pass = false;
    int maxDiff = 0;                   // the largest channel difference seen
    double failingFraction = 0.0;      // failing pixels / all pixels
    std::string message;               // what happened, for the test's failure output
};

// Compares two images of the same size and channel count (two renders, say EGL against
// OSMesa). A size or channel mismatch fails with a message.
CompareResult compareImages(const Image& a, const Image& b, Tolerance tolerance = {});

// Compares `actual` with the golden PNG; see the top of this file.
CompareResult compareToGolden(const Image& actual, const std::filesystem::path& golden,
                              const std::filesystem::path& failureDir, Tolerance tolerance = {});

// tests/golden/<relative> in the source tree.
std::filesystem::path goldenPath(const std::filesystem::path& relative);

// |a - b| per channel, amplified so small differences show (alpha kept opaque).
Image diffImage(const Image& a, const Image& b, int gain = 16);

} // namespace rtgi::test
