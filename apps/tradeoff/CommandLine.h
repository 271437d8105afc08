#pragma once
// rtgi-tradeoff's command line: what a run is asked to do (Options) and where it reads and
// writes, with every default filled in by parse, so that no stage looks at argv or at the
// environment:
//
//     Options o;
//     if (auto exit = parse(argc, argv, o)) return *exit;   // --help, or a bad command line
//     runAll(o);   // may throw UsageError: exit 2, as a bad command line
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtgi::tradeoff {

struct Options {
    std::filesystem::path out;
    int width = 256, height = 256;
    int targetWidth = 512, targetHeight = 512;   // 0: no target cells
    std::vector<std::string> scenes{"sponza", "sibenik", "cornell"};
    int views = -1;   // -1: all in the file
    bool quick = false, fitOnly = false, integrateOnly = false, layersOnly = false;
    std::string backend = "gl";   // --backend: the renderer's (render/BackendRegistry.h)
    bool allowLoad = false;   // a full (timed, reported) run on a busy machine
    int threads = 0;
    int minRays = 256, maxRays = 1024;
    int limitRays = 256;   // the screen-space limit marches the first this many of each pixel's reference rays
    float targetError = 0.01f;
    int warmup = 3, frames = 7;
    std::filesystem::path viewsFile;   // parse's default: apps/tradeoff/views.json of the source tree
    std::filesystem::path scenesDir, cacheDir;
    std::filesystem::path baseline;   // an earlier run's tradeoff.json to compare with (empty: none)
    std::filesystem::path compare;    // a finished run's tradeoff.json to compare with the baseline instead of running
    std::string command;              // the command line as the reports print it
};

// A command line that parses but asks for what cannot be done (an unknown scene, a baseline
// of other frames): reported and exited as a bad command line, found after parse.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Fills `o` from the command line; std::nullopt when there is work to do, else the exit
// code (0 after --help, 2 after a bad command line, its message printed).
std::optional<int> parse(int argc, char** argv, Options& o);

} // namespace rtgi::tradeoff
