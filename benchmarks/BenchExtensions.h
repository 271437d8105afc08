#pragma once
// A flag of rtgi-bench's own (e.g. --thesis-table) that prints a report instead of the
// usual Google Benchmark output. Register one from any benchmark file:
//
//     static const bool registered = rtgi::bench::addCustomMode({"--thesis-table", runTable});
#include <functional>
#include <string>
#include <vector>

namespace rtgi::bench {

struct CustomMode {
    std::string flag;
    std::function<int(int argc, char** argv)> run;
};

std::vector<CustomMode>& customModes();
inline bool addCustomMode(CustomMode mode) {
    customModes().push_back(std::move(mode));
    return true;
}

} // namespace rtgi::bench
