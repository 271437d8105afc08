#pragma once
// The thesis's Figure 11, what rtgi-bench's reports measure against: SSAO with 8, 16 and 32
// samples and 32 blurred, on Park, Sponza and Sibenik, and the fps the thesis measured
// (facts.md: AMD Athlon64 X2 4400+, GeForce 8800GT 512 MB, 2008).
//
//     for (const ThesisRow& r : kThesis)
//         for (int c = 0; c < kFigure11Columns; ++c) rig.run(*rig.scene(r.key), figure11Column(c), 512, 512, {});
#include "ao/AOSettings.h"

namespace rtgi::bench {

struct ThesisRow {
    const char* key;    // FrameRig::scene's
    const char* name;
    int polygons;
    int fps[4];
};
inline constexpr ThesisRow kThesis[] = {{"park", "Park", 29174, {39, 38, 25, 20}},
                                        {"sponza", "Sponza Atrium", 66454, {38, 38, 21, 18}},
                                        {"sibenik", "Sibenik", 80479, {38, 31, 24, 17}}};
inline constexpr int kFigure11Columns = 4;
inline constexpr const char* kColumns[kFigure11Columns] = {"8 samples", "16", "32", "blurred 32"};

inline ao::AOSettings figure11Column(int c) {
    return {.method = ao::AOMethod::SSAO, .samples = c == 0 ? 8 : c == 1 ? 16 : 32, .blur = c == 3};
}

} // namespace rtgi::bench
