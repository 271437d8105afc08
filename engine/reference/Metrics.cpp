#include "reference/Metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "core/Error.h"

namespace rtgi::reference {
namespace {

void checkSizes(const char* who, std::size_t a, std::size_t b, std::size_t mask, int width, int height) {
    if (width < 0 || height < 0) throw Error(who, "negative image size");
    const std::size_t n = std::size_t(width) * std::size_t(height);
    if (a != n || b != n || mask != n)
        throw Error(who, std::to_string(width) + "x" + std::to_string(height) + " needs " + std::to_string(n) +
                             " values in each image and the mask (got " + std::to_string(a) + ", " + std::to_string(b) + ", " +
                             std::to_string(mask) + ")");
}

double clamp01(float v) { return std::isnan(v) ? 0.0 : std::clamp(double(v), 0.0, 1.0); }

// Separable Gaussian filter with zero padding outside the image: run on mask-weighted
// images, dividing by the filtered mask later renormalises the window.
void blur(std::vector<double>& img, int w, int h, const double* k, int radius) {
    std::vector<double> tmp(img.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0;
            for (int d = -radius; d <= radius; ++d)
                if (x + d >= 0 && x + d < w) s += k[d + radius] * img[std::size_t(y) * std::size_t(w) + std::size_t(x + d)];
            tmp[std::size_t(y) * std::size_t(w) + std::size_t(x)] = s;
        }
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            double s = 0;
            for (int d = -radius; d <= radius; ++d)
                if (y + d >= 0 && y + d < h) s += k[d + radius] * tmp[std::size_t(y + d) * std::size_t(w) + std::size_t(x)];
            img[std::size_t(y) * std::size_t(w) + std::size_t(x)] = s;
        }
}

} // namespace

double srgbEncode(double v) {
    v = std::clamp(v, 0.0, 1.0);
    return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

double psnrFromMse(double mse) {
    return mse <= 0.0 ? std::numeric_limits<double>::infinity() : -10.0 * std::log10(mse);
}

double maskedSsim(std::span<const float> a, std::span<const float> b, std::span<const std::uint8_t> mask, int width, int height) {
    checkSizes("maskedSsim", a.size(), b.size(), mask.size(), width, height);
    constexpr int radius = 5; // 11x11
    constexpr double sigma = 1.5, c1 = 0.01 * 0.01, c2 = 0.03 * 0.03;
    double k[2 * radius + 1];
    for (int d = -radius; d <= radius; ++d) k[d + radius] = std::exp(-0.5 * d * d / (sigma * sigma));
    const std::size_t n = a.size();
    std::vector<double> m(n), ma(n), mb(n), maa(n), mbb(n), mab(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double w = mask[i] ? 1.0 : 0.0, x = clamp01(a[i]), y = clamp01(b[i]);
        m[i] = w;
        ma[i] = w * x;
        mb[i] = w * y;
        maa[i] = w * x * x;
        mbb[i] = w * y * y;
        mab[i] = w * x * y;
    }
    for (auto* img : {&m, &ma, &mb, &maa, &mbb, &mab}) blur(*img, width, height, k, radius);
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!mask[i]) continue;
        const double W = m[i]; // > 0: the centre itself is covered
        const double mx = ma[i] / W, my = mb[i] / W;
        // Clamp tiny negative variances from cancellation.
        const double vx = std::max(0.0, maa[i] / W - mx * mx), vy = std::max(0.0, mbb[i] / W - my * my);
        const double cxy = mab[i] / W - mx * my;
        sum += ((2 * mx * my + c1) * (2 * cxy + c2)) / ((mx * mx + my * my + c1) * (vx + vy + c2));
        ++count;
    }
    if (count == 0) throw Error("maskedSsim", "no covered pixels");
    return sum / double(count);
}

AoMetrics compareAO(std::span<const float> estimate, std::span<const float> reference, std::span<const std::uint8_t> mask,
                    int width, int height) {
    checkSizes("compareAO", estimate.size(), reference.size(), mask.size(), width, height);
    AoMetrics r;
    double sumAbs = 0, sumSq = 0, sum = 0, sumSqSrgb = 0;
    for (std::size_t i = 0; i < estimate.size(); ++i) {
        if (!mask[i]) continue;
        const double x = clamp01(estimate[i]), y = clamp01(reference[i]), e = x - y;
        ++r.pixels;
        if (std::isnan(estimate[i]) || std::isnan(reference[i])) ++r.nanPixels;
        sum += e;
        sumAbs += std::abs(e);
        sumSq += e * e;
        r.maxAbsError = std::max(r.maxAbsError, std::abs(e));
        const double es = srgbEncode(1.0 - x) - srgbEncode(1.0 - y);
        sumSqSrgb += es * es;
    }
    if (r.pixels == 0) throw Error("compareAO", "no covered pixels");
    const double n = double(r.pixels);
    r.mae = sumAbs / n;
    r.rmse = std::sqrt(sumSq / n);
    r.bias = sum / n;
    r.psnrLinear = psnrFromMse(sumSq / n);
    r.psnrSrgbVisibility = psnrFromMse(sumSqSrgb / n);
    r.ssim = maskedSsim(estimate, reference, mask, width, height);
    return r;
}

} // namespace rtgi::reference
