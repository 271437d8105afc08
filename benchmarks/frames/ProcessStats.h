#pragma once
// What the benchmark reports say about the machine while they run: the load average (a
// timing is only worth quoting when it starts near the benchmark's own thread count) and
// the process's CPU time, which moves less with other load than wall time does.
//
//     std::printf("load average: %s\n", rtgi::bench::loadAverage().c_str());
//     const double t0 = rtgi::bench::processCpuMs();   // ... frames ...; processCpuMs() - t0
#include <string>

#include <sys/resource.h>

#include "MachineLoad.h"

namespace rtgi::bench {

// The 1, 5 and 15 minute load averages, "1.02 2.24 4.18" (MachineLoad.h).
inline std::string loadAverage() { return cli::loadAverageText(); }

// CPU time of the whole process, every thread (llvmpipe's rasterizer threads included), ms.
inline double processCpuMs() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) * 1e-3; };
    return ms(u.ru_utime) + ms(u.ru_stime);
}

} // namespace rtgi::bench
