#include "ImageCompare.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace rtgi::test {

namespace {

std::string sizeText(const Image& i) {
    return std::to_string(i.width) + "x" + std::to_string(i.height) + "x" + std::to_string(i.channels);
}

bool updateGolden() {
    const char* v = std::getenv("RTGI_UPDATE_GOLDEN");
    return v && std::strcmp(v, "1") == 0;
}

// CI is set by CI services (and by our .ci/run's caller); a run there must only compare.
bool underCi() {
    const char* v = std::getenv("CI");
    return v && *v && std::strcmp(v, "0") != 0 && std::strcmp(v, "false") != 0;
}

// Sums of differences over a set of values, turned into the whole-image measures.
struct DiffSums {
    double absolute = 0, signedSum = 0, squared = 0;
    std::size_t count = 0;
    void add(int d) {
        absolute += std::abs(d);
        signedSum += d;
        squared += double(d) * d;
        ++count;
    }
    double meanAbs() const { return count ? absolute / double(count) : 0.0; }
    double meanSigned() const { return count ? signedSum / double(count) : 0.0; }
    double psnr() const {
        const double mse = count ? squared / double(count) : 0.0;
        return mse > 0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
    }
};

bool sameShape(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.channels == b.channels;
}

// The per-pixel part: a pixel fails when one of its channels differs by more than allowed.
CompareResult comparePixels(const Image& a, const Image& b, const Tolerance& tolerance) {
    CompareResult r;
    if (!sameShape(a, b)) {
        r.failingFraction = 1.0;
        r.maxDiff = 255;
        r.message = "image sizes differ: " + sizeText(a) + " against " + sizeText(b);
        return r;
    }
    const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
    std::size_t failing = 0;
    for (std::size_t p = 0; p < n; ++p) {
        int worst = 0;
        for (int c = 0; c < a.channels; ++c)
            worst = std::max(worst, std::abs(a.pixels[p * a.channels + c] - b.pixels[p * b.channels + c]));
        r.maxDiff = std::max(r.maxDiff, worst);
        if (worst > tolerance.maxChannelDiff) ++failing;
    }
    r.failingFraction = n ? static_cast<double>(failing) / static_cast<double>(n) : 0.0;
    r.pass = r.failingFraction <= tolerance.maxFailingFraction;
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%zu of %zu pixels (%.4f%%) differ by more than %d (allowed %.4f%%); largest channel difference %d",
                  failing, n, 100.0 * r.failingFraction, tolerance.maxChannelDiff,
                  100.0 * tolerance.maxFailingFraction, r.maxDiff);
    r.message = buf;
    return r;
}

// Applies one whole-image bound (off when `limit` is 0) and says how it went.
void checkBound(CompareResult& r, const char* what, double value, double limit, bool atMost, const char* unit) {
    if (limit <= 0) return;
    const bool ok = atMost ? value <= limit : value >= limit;
    char buf[160];
    std::snprintf(buf, sizeof buf, "; %s %.4g%s (%s %.4g)%s", what, value, unit, atMost ? "at most" : "at least", limit,
                  ok ? "" : " FAILED");
    r.message += buf;
    r.pass = r.pass && ok;
}

// Turns an image into the RGBA layout goldens are stored in.
Image asRgba(const Image& img) {
    if (img.channels == 4) return img;
    Image four(img.width, img.height, 4);
    for (std::size_t p = 0; p < static_cast<std::size_t>(img.width) * img.height; ++p)
        for (int c = 0; c < 4; ++c)
            four.pixels[p * 4 + c] = c < img.channels ? img.pixels[p * img.channels + c]
                                     : c == 3         ? 255
                                                      : img.pixels[p * img.channels];
    return four;
}

} // namespace

bool loadPng(const std::filesystem::path& path, Image& out) {
    // Pixels are stored as they are, alpha unassociated: without this OIIO premultiplies
    // on read and divides on write, and a pixel with alpha < 255 would not round-trip.
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path.string(), &config);
    if (!in) {
        (void)OIIO::geterror();   // clear OIIO's per-thread error so it does not pile up
        return false;
    }
    const OIIO::ImageSpec& spec = in->spec();
    const int w = spec.width, h = spec.height, c = spec.nchannels;
    if (w <= 0 || h <= 0 || c < 1) return false;
    std::vector<std::uint8_t> raw(static_cast<std::size_t>(w) * h * c);
    if (!in->read_image(0, 0, 0, c, OIIO::TypeDesc::UINT8, raw.data())) {
        (void)in->geterror();
        return false;
    }
    in->close();
    Image img(w, h, 4);
    for (std::size_t p = 0; p < static_cast<std::size_t>(w) * h; ++p) {
        const std::uint8_t* s = &raw[p * c];
        std::uint8_t* d = &img.pixels[p * 4];
        if (c >= 3) { d[0] = s[0]; d[1] = s[1]; d[2] = s[2]; }
        else { d[0] = d[1] = d[2] = s[0]; }
        d[3] = c == 4 ? s[3] : c == 2 ? s[1] : 255;
    }
    out = std::move(img);
    return true;
}

void savePng(const std::filesystem::path& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.channels < 1 || image.channels > 4 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) * image.height * image.channels)
        throw std::runtime_error(path.string() + ": cannot save a malformed image (" + sizeText(image) + ")");
    if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
    auto out = OIIO::ImageOutput::create(path.string());
    if (!out) throw std::runtime_error(path.string() + ": no image writer: " + OIIO::geterror());
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    if (!out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data())) {
        const std::string why = out->geterror();
        throw std::runtime_error(path.string() + ": cannot write: " + why);
    }
    out->close();
}

Image diffImage(const Image& a, const Image& b, int gain) {
    Image d(a.width, a.height, 4);
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) return d;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            const std::uint8_t* pa = a.at(x, y);
            const std::uint8_t* pb = b.at(x, y);
            std::uint8_t* pd = d.at(x, y);
            for (int c = 0; c < 3; ++c) {
                const int k = std::min(c, a.channels - 1);
                pd[c] = static_cast<std::uint8_t>(std::min(255, std::abs(pa[k] - pb[k]) * gain));
            }
            // An alpha difference shows in all three colour channels.
            if (a.channels == 4 && pa[3] != pb[3])
                for (int c = 0; c < 3; ++c)
                    pd[c] = static_cast<std::uint8_t>(std::max<int>(pd[c], std::min(255, std::abs(pa[3] - pb[3]) * gain)));
            pd[3] = 255;
        }
    return d;
}

CompareResult compareImages(const Image& a, const Image& b, Tolerance tolerance) {
    CompareResult r = comparePixels(a, b, tolerance);
    if (!sameShape(a, b)) return r;
    DiffSums sums;
    const int colours = std::min(a.channels, 3);
    for (std::size_t p = 0; p < static_cast<std::size_t>(a.width) * a.height; ++p)
        for (int c = 0; c < colours; ++c) sums.add(a.pixels[p * a.channels + c] - b.pixels[p * b.channels + c]);
    r.meanDiff = sums.meanAbs();
    r.meanBias = sums.meanSigned();
    r.psnr = sums.psnr();
    checkBound(r, "mean difference", r.meanDiff, tolerance.maxMeanDiff, true, " levels");
    checkBound(r, "mean bias", std::abs(r.meanBias), tolerance.maxMeanBias, true, " levels");
    checkBound(r, "PSNR", r.psnr, tolerance.minPsnr, false, " dB");
    return r;
}

CompareResult compareOcclusion(const Image& a, const Image& b, const OcclusionTolerance& tolerance) {
    CompareResult r = comparePixels(a, b, tolerance.pixels);
    if (!sameShape(a, b)) return r;
    DiffSums sums;
    double goldenOcclusion = 0;
    const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t p = 0; p < n; ++p) {
        const int occA = 255 - a.pixels[p * a.channels], occB = 255 - b.pixels[p * b.channels];
        sums.add(occA - occB);
        goldenOcclusion += occB;
    }
    goldenOcclusion = n ? goldenOcclusion / double(n) : 0.0;
    // An unoccluded golden has no scale to be relative to; one level stands in for it.
    const double scale = std::max(goldenOcclusion, 1.0);
    r.meanDiff = sums.meanAbs() / scale;
    r.meanBias = sums.meanSigned() / scale;
    r.psnr = sums.psnr();
    char buf[96];
    std::snprintf(buf, sizeof buf, "; golden mean occlusion %.2f levels", goldenOcclusion);
    r.message += buf;
    checkBound(r, "relative occlusion error", r.meanDiff, tolerance.maxRelativeError, true, "");
    checkBound(r, "relative occlusion bias", std::abs(r.meanBias), tolerance.maxRelativeBias, true, "");
    checkBound(r, "occlusion PSNR", r.psnr, tolerance.minPsnr, false, " dB");
    return r;
}

namespace {

// Loads the golden and runs `compare(actual, golden)`, or approves under
// RTGI_UPDATE_GOLDEN=1 (refused under CI); writes expected/actual/diff on failure.
template <class Compare>
CompareResult compareWithGolden(const Image& actualIn, const std::filesystem::path& golden,
                                const std::filesystem::path& failureDir, Compare compare) {
    const std::string name = golden.stem().string();
    if (updateGolden()) {
        CompareResult r;
        if (underCi()) {
            r.message = "RTGI_UPDATE_GOLDEN=1 is refused while CI is set: a CI run compares and never approves " +
                        golden.string() + " (approve goldens on a developer's machine, see tests/golden/README.md)";
            std::fprintf(stderr, "[golden] %s\n", r.message.c_str());
            return r;
        }
        savePng(golden, actualIn);
        r.pass = true;
        r.message = "RTGI_UPDATE_GOLDEN=1: wrote " + golden.string() + " (" + sizeText(actualIn) +
                    "); review it and commit it";
        std::fprintf(stderr, "[golden] %s\n", r.message.c_str());
        return r;
    }
    Image expected;
    if (!loadPng(golden, expected)) {
        CompareResult r;
        r.failingFraction = 1.0;
        r.maxDiff = 255;
        const auto actualPath = failureDir / (name + "-actual.png");
        savePng(actualPath, actualIn);
        r.message = "golden image " + golden.string() + " is missing or unreadable; the render is in " +
                    actualPath.string() + ". To approve it, rerun the test with RTGI_UPDATE_GOLDEN=1 " +
                    "(see tests/golden/README.md) and commit the new file";
        return r;
    }
    const Image a = asRgba(actualIn);   // goldens are stored RGBA; compare like with like
    CompareResult r = compare(a, expected);
    r.message = golden.string() + ": " + r.message;
    if (!r.pass) {
        std::vector<std::filesystem::path> written = {failureDir / (name + "-expected.png"),
                                                      failureDir / (name + "-actual.png")};
        savePng(written[0], expected);
        savePng(written[1], a);
        if (a.width == expected.width && a.height == expected.height) {
            written.push_back(failureDir / (name + "-diff.png"));
            savePng(written.back(), diffImage(a, expected));
        }
        r.message += "; wrote";
        for (const auto& w : written) {
            r.message += ' ';
            r.message += w.string();
        }
    }
    return r;
}

} // namespace

CompareResult compareToGolden(const Image& actual, const std::filesystem::path& golden,
                              const std::filesystem::path& failureDir, Tolerance tolerance) {
    return compareWithGolden(actual, golden, failureDir,
                             [&](const Image& a, const Image& b) { return compareImages(a, b, tolerance); });
}

CompareResult compareOcclusionToGolden(const Image& actual, const std::filesystem::path& golden,
                                       const std::filesystem::path& failureDir, const OcclusionTolerance& tolerance) {
    return compareWithGolden(actual, golden, failureDir,
                             [&](const Image& a, const Image& b) { return compareOcclusion(a, b, tolerance); });
}

std::filesystem::path goldenPath(const std::filesystem::path& relative) {
    return std::filesystem::path(RTGI_SOURCE_DIR) / "tests" / "golden" / relative;
}

} // namespace rtgi::test
