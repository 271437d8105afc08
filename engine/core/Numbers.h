#pragma once
// Small numeric and text helpers the tools' reports share (benchmarks, rtgi-tradeoff,
// the demo's overlay):
//
//     median({3, 1, 2});               // 2; the mean of the middle two for an even count
//     formatNumber("%.1f ms", 2.25);   // "2.2 ms": one printf conversion of a double
//     fixed(1.0 / 0.0, 2);             // "inf"; fixed(0.125, 2) is "0.13"
//     cpuModel();                      // "AMD EPYC ...", from /proc/cpuinfo
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace rtgi {

// NaN for an empty vector.
inline double median(std::vector<double> v) {
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// `format` holds one printf conversion of a double (and any text around it).
inline std::string formatNumber(const char* format, double v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

// `decimals` digits after the point; "inf", "-inf" and "nan" spelled out.
inline std::string fixed(double v, int decimals = 2) {
    if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
    if (std::isnan(v)) return "nan";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// The processor's model name as Linux reports it; "unknown CPU" elsewhere.
inline std::string cpuModel() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            const auto c = line.find(':');
            if (c != std::string::npos) return line.substr(c + 2);
        }
    return "unknown CPU";
}

} // namespace rtgi
