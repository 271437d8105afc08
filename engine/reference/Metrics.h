#pragma once
// How far an AO estimate is from the reference, on AO-only images.
//
// Inputs are occlusion images (AO in [0,1], 0 = open), width*height floats in any pixel
// order shared by all three arrays, and a mask (nonzero = covered) so sky/background pixels
// count nowhere. Values are clamped to [0,1] first (an estimate may overshoot); a NaN
// compares as 0 and is counted in nanPixels, so a broken pass cannot hide.
//
//     AoMetrics m = compareAO(estimate, reference.ao, gbuffer.covered, w, h);
//     std::printf("PSNR %.2f dB (sRGB visibility), bias %+.4f\n", m.psnrSrgbVisibility, m.bias);
//
// Definitions, over the N covered pixels, e = estimate - reference (linear occlusion):
// - mae = mean |e|; rmse = sqrt(mean e^2); bias = mean e (> 0: the estimate over-occludes;
//   a method that under-occludes, as LearnOpenGL's SSAO does, has bias < 0); maxAbsError.
// - psnrLinear = 10 log10(1 / mean e^2) on linear occlusion (peak 1).
// - psnrSrgbVisibility: XeGTAO's protocol. Both images become visibility 1 - AO, are
//   encoded with the sRGB transfer function (IEC 61966-2-1, piecewise, on floats; no 8-bit
//   quantisation) and compared as above. sRGB stretches the dark (occluded) end, where
//   the eye looks. +infinity when the images are equal.
// - ssim: Wang et al. 2004 on linear occlusion in [0,1], Gaussian 11x11 window,
//   sigma 1.5, C1 = 0.01^2, C2 = 0.03^2, averaged over covered pixels. The window's weights
//   are renormalised over the covered, in-image pixels under it, so background and the
//   image border never enter a local mean or variance (and tiny images work).
//
// Throws rtgi::Error when sizes disagree or no pixel is covered.
#include <cstddef>
#include <cstdint>
#include <span>

namespace rtgi::reference {

struct AoMetrics {
    std::size_t pixels = 0;    // covered pixels compared
    std::size_t nanPixels = 0; // covered pixels where either image is NaN (compared as 0)
    double mae = 0, rmse = 0, bias = 0, maxAbsError = 0;
    double psnrLinear = 0, psnrSrgbVisibility = 0;
    double ssim = 0;
};

AoMetrics compareAO(std::span<const float> estimate, std::span<const float> reference,
                    std::span<const std::uint8_t> mask, int width, int height);

// Masked SSIM alone (as defined above) on any two [0,1] images.
double maskedSsim(std::span<const float> a, std::span<const float> b, std::span<const std::uint8_t> mask,
                  int width, int height);

// The sRGB transfer function (linear -> encoded), for x in [0,1].
double srgbEncode(double linear);

// PSNR in dB for a given mean squared error on [0,1] data; +infinity for mse == 0.
double psnrFromMse(double mse);

} // namespace rtgi::reference
