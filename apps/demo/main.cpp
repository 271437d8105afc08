// rtgi-demo: the thesis demo application. See --help.
#include "BuiltinBackends.h"
#include "CApp.h"
#include "CommandLine.h"

int main(int argc, char** argv) {
    rtgi::demo::DemoOptions options;
    if (auto exit = rtgi::demo::parseCommandLine(argc, argv, options)) return *exit;
    rtgi::registerBuiltinBackends();
    rtgi::demo::CApp app(options);
    return app.run(options.app);
}
