#pragma once
// rtgi-demo's command line (CLI11, apps/cli/ProgramOptions.h). Unknown or malformed options
// are usage errors (exit 2) with a message naming the option; --help lists every option.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ao/AOSettings.h"
#include "app/CBasicApplication.h"
#include "ao/AOOverrides.h"

namespace rtgi::demo {

struct DemoOptions {
    ApplicationOptions app;
    ao::AOSettings ao;             // the AO frame's settings at start
    std::string scene;             // a scene file (.json) or a model file (3DS, OBJ, MD2); empty: built-in
    std::vector<std::string> dataDirs;   // --data, searched before RTGI_DATA and the defaults
    std::string aoOut;             // write the occlusion buffer alone (EXR float, PNG 16-bit)
    std::optional<glm::vec3> eye, target;   // --camera
    ao::AOOverrides aoGiven;           // the AO options given on the command line (win over a scene file's)
    std::optional<bool> overlay;   // --overlay / --no-overlay; default: on in a window, off headless
    std::string screenshotDir = ".";   // where F12 / P put rtgi-YYYYMMDD-HHMMSS-mmm.png
    bool printCamera = false;      // print the final camera pose
    bool printOverlayBox = false;  // print the overlay's pixel rectangle (tests)
    bool printPaths = false;       // print where shaders, fonts and scenes were found
    int instances = 1;             // MD2 model file: a grid of this many animated instances
    std::string animation;         // MD2 model file: what they play (empty: stand, or the first)
    bool cpuAnimation = false;     // MD2: AnimationPath::Cpu
    bool waitReference = false;    // --wait-reference: the frame after F9 waits for the reference AO
    // The 3D frame at a scale of the window (ScaledFrame.h). Neither given: in a window the
    // scale follows 30 fps, headless it is 1. --render-scale alone fixes it; --target-fps
    // F > 0 lets it follow F (from --render-scale, else 1); --target-fps 0 fixes it.
    std::optional<float> renderScale;
    std::optional<double> targetFps;
    bool printRenderScale = false; // print each frame's scale and time (tests, tuning)
};

// Fills `options`; std::nullopt when the demo should run, else the exit code to return
// (0 after --help, 2 after a bad command line, its message and the help printed).
std::optional<int> parseCommandLine(int argc, char** argv, DemoOptions& options);

} // namespace rtgi::demo
