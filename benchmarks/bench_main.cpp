// rtgi-bench's entry point. Benchmarks register themselves from the other files here;
// a part that needs a custom report (the thesis table) handles its own flag first.
#include <benchmark/benchmark.h>

#include <functional>
#include <string_view>
#include <vector>

#include "BenchExtensions.h"

namespace rtgi::bench {
std::vector<CustomMode>& customModes() {
    static std::vector<CustomMode> modes;
    return modes;
}
} // namespace rtgi::bench

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        for (auto& mode : rtgi::bench::customModes())
            if (std::string_view(argv[i]) == mode.flag) return mode.run(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
