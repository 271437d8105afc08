#pragma once
// rtgi-demo's command line. Unknown or malformed options are usage errors (exit 2) with a
// message naming the option.
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "app/CBasicApplication.h"

namespace rtgi::demo {

struct DemoOptions {
    ApplicationOptions app;
    std::string scene;             // a model file (3DS, OBJ, MD2); empty: the built-in scene
    std::string aoOut;             // write the occlusion buffer alone (EXR float, PNG 16-bit)
    std::optional<glm::vec3> eye, target;   // --camera
    bool radiusGiven = false;
    bool help = false;
};

// Throws rtgi::Error with a message for the user on a bad command line.
DemoOptions parseCommandLine(int argc, char** argv);
const char* usageText();

} // namespace rtgi::demo
