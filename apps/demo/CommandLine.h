#pragma once
// rtgi-demo's command line. Unknown or malformed options are usage errors (exit 2) with a
// message naming the option.
#include <optional>
#include <string>

#include "app/CBasicApplication.h"

namespace rtgi::demo {

struct DemoOptions {
    ApplicationOptions app;
    bool help = false;
};

// Throws rtgi::Error with a message for the user on a bad command line.
DemoOptions parseCommandLine(int argc, char** argv);
const char* usageText();

} // namespace rtgi::demo
