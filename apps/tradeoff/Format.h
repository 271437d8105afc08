#pragma once
// How rtgi-tradeoff writes what it measures, the same in every stage: a progress line on
// standard error, a number with fixed decimals (tables and progress), a JSON number that is
// null where it is not finite (JSON has no infinity), and a PSNR capped for tables and means.
//
//     progress("[" + tag + "] " + fmt(db) + " dB");   // "[cornell v2] 23.41 dB"
//     j["psnr"] = num(m.psnrLinear);                  // null for identical images
//     sum += capped(m.psnrSrgbVisibility);            // +infinity would rule any mean
#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include <nlohmann/json.hpp>

#include "core/Numbers.h"

namespace rtgi::tradeoff {

inline void progress(const std::string& s) { std::cerr << s << std::endl; }
inline std::string fmt(double v, int decimals = 2) { return fixed(v, decimals); }
inline nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }
// PSNR is +infinity for identical images; tables and means cap it.
inline double capped(double db) { return std::min(db, 99.0); }

} // namespace rtgi::tradeoff
