#pragma once
// What the AO golden tests allow, in one place: golden_test.cpp compares renders with these,
// and golden_sensitivity_test.cpp proves the same bounds reject real changes (occlusion
// scaled by 0.9 and 1.1, AO turned off in the frame).
//
// Per pixel (the driver-noise part):
//  - AO only: a grey level may differ by 24 on at most 1 % of pixels. Each occlusion value
//    is a sum of per-sample threshold decisions (SSAO: behind the surface? above P's tangent
//    plane? HAAO: inside r_far?); another llvmpipe build or CPU (FMA contraction, AVX width)
//    can flip a decision that lies on its threshold, and one flipped sample of 16 moves a
//    pixel by 255/16 = 16 levels. 24 allows one flip (and blur spreading it), 1 % allows
//    such pixels along creases.
//  - Frame: 16 levels on 1 %: the AO scales only the ambient term, so the same flips move
//    the frame less; mipmapped texture filtering is the other driver-dependent rounding.
//  - Method none: 4 levels on 0.5 %, texture filtering only.
// Whole image (the part that catches a change spread thinly over every pixel, which the
// per-pixel bound lets through): flips go both ways and touch few pixels, so their mean
// moves little, while a weaker or stronger AO moves every occluded pixel the same way.
//  - AO only, on occlusion (255 - grey), relative to the golden's mean occlusion: mean
//    absolute error at most 4 %, bias at most 3 %; scaling occlusion by 0.9 or 1.1 gives
//    about 10 % of both. Occlusion PSNR at least 30 dB.
//  - Frame: mean difference at most 0.6 levels and bias at most 0.4 levels per channel;
//    AO on against off moves these goldens' frames by 1.9 to 14 levels (measured in
//    golden_sensitivity_test.cpp, which fails if a pair comes within 3x the bias bound).
#include "ImageCompare.h"

namespace rtgi::test::golden {

inline constexpr OcclusionTolerance kAoOnly{
    .pixels = {.maxChannelDiff = 24, .maxFailingFraction = 0.01},
    .maxRelativeError = 0.04,
    .maxRelativeBias = 0.03,
    .minPsnr = 30.0,
};

inline constexpr Tolerance kFrame{
    .maxChannelDiff = 16, .maxFailingFraction = 0.01, .maxMeanDiff = 0.6, .maxMeanBias = 0.4, .minPsnr = 0.0};

inline constexpr Tolerance kFrameNoAo{
    .maxChannelDiff = 4, .maxFailingFraction = 0.005, .maxMeanDiff = 0.6, .maxMeanBias = 0.4, .minPsnr = 0.0};

} // namespace rtgi::test::golden
