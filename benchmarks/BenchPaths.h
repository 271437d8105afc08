#pragma once
// Where rtgi-bench finds its data and the programs it times. The build's paths are compiled
// into BenchPaths.cpp alone, so every other benchmark object is the same whichever folder the
// tree was built in (a fresh clone, the mutation run's copy) and comes from the compiler cache.
#include <string>

namespace rtgi::bench {

// The shared scenes: $RTGI_SCENES, else ../shared/scenes beside the source tree.
std::string scenesDir();
// rtgi-convert as this build made it (the converter benchmark spawns it).
std::string convertPath();

} // namespace rtgi::bench
