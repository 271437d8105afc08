#include "MachineLoad.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace rtgi::cli {

std::string loadAverageText() {
    std::ifstream in("/proc/loadavg");
    std::string a, b, c;
    if (!(in >> a >> b >> c)) return "unknown";
    return a + " " + b + " " + c;
}

std::optional<double> oneMinuteLoad() {
    std::ifstream in("/proc/loadavg");
    double one = 0;
    if (!(in >> one)) return std::nullopt;
    return one;
}

double quietLoad() {
    const char* env = std::getenv("RTGI_QUIET_LOAD");
    if (!env || !*env) return kQuietLoad;
    char* end = nullptr;
    const double v = std::strtod(env, &end);
    return *end == '\0' && std::isfinite(v) ? v : kQuietLoad;
}

std::optional<std::string> busyMachine(bool allowLoad) {
    if (allowLoad) return std::nullopt;
    const auto load = oneMinuteLoad();
    const double quiet = quietLoad();
    if (!load || *load <= quiet) return std::nullopt;
    char text[320];
    std::snprintf(text, sizeof text,
                  "the one-minute load average is %.2f, above %.2g: this run's timings would not be quiet ones. Wait until "
                  "nothing else runs (builds, tests, other sessions), or pass --allow-load to start anyway",
                  *load, quiet);
    return std::string(text);
}

} // namespace rtgi::cli
