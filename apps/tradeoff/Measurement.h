#pragma once
// One setting of one method measured on one view: the setting (Config), its GPU time
// (Timing: min / median / max of the timed frames), and its error against the view's
// reference and screen-space limit (Result). Fit, sweep and target cells all produce Results;
// the reports read them.
//
//     Config c{familyIndex, settings, radiusIndex};
//     c.label();   // "16 spl, blur, r1, fp16, full": a measurement's name in every report
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "Format.h"
#include "ao/AOSettings.h"
#include "reference/Metrics.h"

namespace rtgi::tradeoff {

struct Config {
    std::size_t family = 0;   // index into families()
    ao::AOSettings s;
    int radiusIndex = 0;
    std::string label() const {
        return std::to_string(s.samples) + " spl, " + (s.blur ? "blur" : "no blur") + ", r" + std::to_string(radiusIndex) + ", " +
               (s.fp32 ? "fp32" : "fp16") + ", " + (s.halfResolution ? "half" : "full");
    }
};

// min / median / max of timed frames.
struct Spread {
    double min = NAN, median = NAN, max = NAN;
    static Spread of(const std::vector<double>& v) {
        if (v.empty()) return {};
        return {*std::min_element(v.begin(), v.end()), rtgi::median(v), *std::max_element(v.begin(), v.end())};
    }
    std::string text() const { return fmt(median) + " (" + fmt(min) + "–" + fmt(max) + ")"; }
    nlohmann::json toJson() const { return {{"min", num(min)}, {"median", num(median)}, {"max", num(max)}}; }
};

struct Timing {
    Spread ms, aoMs, wallMs;   // every pass (GPU), the AO's passes (GPU), the frame on the wall clock
};

struct Result {
    std::string scene;
    int view = 0;
    bool fit = false;   // measured on a fitting view
    int width = 0;
    std::string family, settings;   // the family's key and config.label()
    Config config;
    Timing t;
    reference::AoMetrics m;       // against the reference
    double vsLimitDb = 0;         // PSNR sRGB against the view's best-T limit
    double limitInfDb = 0, limitBestDb = 0;
    // The share of the last frame's rays the method handed to the BVH (the hybrid,
    // CAORenderer::rayCounts); NaN for a method that does not count them.
    double bvhRayShare = NAN;
};

} // namespace rtgi::tradeoff
