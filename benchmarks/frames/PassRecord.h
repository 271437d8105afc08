#pragma once
// A --thesis-table run's per-pass numbers kept in a file, so two builds measured one
// after the other give one before/after table (`--save` writes it, `--before` reads it):
//
//     rtgi-bench --thesis-table --save before.json          # the old build
//     rtgi-bench --thesis-table --before before.json        # the new build: "was" and ratios
//
// One cell per (radius table, scene, configuration): each pass's median and quartiles
// (GPU ms, timer queries) in the renderer's order, the wall-clock frame and the
// fetch-bound pass. A file that does not parse, or whose frame size or cells are not this
// run's, throws rtgi::Error naming the file and the JSON pointer of the place.
#include <string>
#include <vector>

#include "frames/FrameRig.h"

namespace rtgi::bench {

struct PassCell {
    std::string table, scene, config;   // e.g. "thesis-radius", "Sponza Atrium", "16"
    std::vector<std::pair<std::string, Quartiles>> passes;
    Quartiles frame, fetch;

    std::string key() const { return scene + " / " + config + " (" + table + ")"; }
    const Quartiles* pass(const std::string& name) const;
};

struct PassRecord {
    std::string size;        // "512x512"
    std::string renderer;    // informative only: a GPU run may be compared with a CPU run
    std::vector<PassCell> cells;

    const PassCell* find(const std::string& table, const std::string& scene, const std::string& config) const;
};

PassCell toCell(std::string table, std::string scene, std::string config, const FrameStats& st);

void savePassRecord(const std::string& file, const PassRecord& record);
PassRecord loadPassRecord(const std::string& file);
// Throws unless `before` holds exactly the cells of `now`, at its frame size.
void requireSameCells(const std::string& file, const PassRecord& before, const PassRecord& now);

} // namespace rtgi::bench
