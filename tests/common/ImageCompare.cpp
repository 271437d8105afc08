#include "ImageCompare.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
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
    CompareResult r;
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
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

CompareResult compareToGolden(const Image& actual, const std::filesystem::path& golden,
                              const std::filesystem::path& failureDir, Tolerance tolerance) {
    const std::string name = golden.stem().string();
    if (updateGolden()) {
        savePng(golden, actual);
        CompareResult r;
        r.pass = true;
        r.message = "RTGI_UPDATE_GOLDEN=1: wrote " + golden.string() + " (" + sizeText(actual) +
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
        savePng(actualPath, actual);
        r.message = "golden image " + golden.string() + " is missing or unreadable; the render is in " +
                    actualPath.string() + ". To approve it, rerun the test with RTGI_UPDATE_GOLDEN=1 " +
                    "(see tests/golden/README.md) and commit the new file";
        return r;
    }
    // Goldens are stored RGBA; compare like with like.
    Image a = actual;
    if (a.channels != 4) {
        Image four(a.width, a.height, 4);
        for (std::size_t p = 0; p < static_cast<std::size_t>(a.width) * a.height; ++p)
            for (int c = 0; c < 4; ++c)
                four.pixels[p * 4 + c] = c < a.channels ? a.pixels[p * a.channels + c]
                                         : c == 3       ? 255
                                                        : a.pixels[p * a.channels];
        a = std::move(four);
    }
    CompareResult r = compareImages(a, expected, tolerance);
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

std::filesystem::path goldenPath(const std::filesystem::path& relative) {
    return std::filesystem::path(RTGI_SOURCE_DIR) / "tests" / "golden" / relative;
}

} // namespace rtgi::test
