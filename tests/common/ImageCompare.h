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
// Tolerance's whole-image bounds (mean difference, bias, PSNR) and compareOcclusion for
// AO-only images catch changes too thin for the per-pixel bound.
//
// RTGI_UPDATE_GOLDEN=1 turns every comparison into an approval: the actual image is
// written as the golden and the comparison passes (and says so). With CI set it is refused:
// the comparison fails and says why, so a CI run can never approve its own output. See
// tests/golden/README.md.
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
    // Whole-image bounds over the colour channels, off at 0. A change spread thinly over
    // every pixel (a light 10 % dimmer, AO turned off where the ambient term is small)
    // passes the per-pixel bound above; these catch it.
    double maxMeanDiff = 0.0;          // mean |a - b| per colour channel, in levels
    double maxMeanBias = 0.0;          // |mean (a - b)|: the image as a whole darker or brighter
    double minPsnr = 0.0;              // 10 log10(255^2 / mean squared difference), dB
};

// An AO-only image (visibility as grey, occlusion = 255 - grey) is judged on occlusion, and
// its whole-image bounds are relative to the golden's mean occlusion, so that "10 % less
// occlusion" means the same on a mostly open Cornell box and in a dark arcade.
struct OcclusionTolerance {
    Tolerance pixels;                  // per-pixel bound on the grey values (whole-image fields unused)
    double maxRelativeError = 0.0;     // mean |occ_a - occ_g| / mean occ_g, off at 0
    double maxRelativeBias = 0.0;      // |mean (occ_a - occ_g)| / mean occ_g, off at 0
    double minPsnr = 0.0;              // PSNR of occlusion (peak 255), dB, off at 0
};

struct CompareResult {
    bool pass = false;
    int maxDiff = 0;                   // the largest channel difference seen
    double failingFraction = 0.0;      // failing pixels / all pixels
    double meanDiff = 0.0;             // mean absolute difference (levels; relative for occlusion)
    double meanBias = 0.0;             // mean signed difference a - b (levels; relative for occlusion)
    double psnr = 0.0;                 // dB; infinity when the images are equal
    std::string message;               // what happened, for the test's failure output
};

// Compares two images of the same size and channel count (two renders, say EGL against
// OSMesa). A size or channel mismatch fails with a message.
CompareResult compareImages(const Image& a, const Image& b, Tolerance tolerance = {});

// Compares two AO-only images on occlusion (255 - red channel); `b` is the reference.
CompareResult compareOcclusion(const Image& a, const Image& b, const OcclusionTolerance& tolerance);

// Compares `actual` with the golden PNG; see the top of this file.
CompareResult compareToGolden(const Image& actual, const std::filesystem::path& golden,
                              const std::filesystem::path& failureDir, Tolerance tolerance = {});

// The same for an AO-only image, judged by compareOcclusion.
CompareResult compareOcclusionToGolden(const Image& actual, const std::filesystem::path& golden,
                                       const std::filesystem::path& failureDir, const OcclusionTolerance& tolerance);

// tests/golden/<relative> in the source tree.
std::filesystem::path goldenPath(const std::filesystem::path& relative);

// |a - b| per channel, amplified so small differences show (alpha kept opaque).
Image diffImage(const Image& a, const Image& b, int gain = 16);

} // namespace rtgi::test
