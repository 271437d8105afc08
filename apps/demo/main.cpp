// rtgi-demo: the thesis demo application. See --help.
#include <cstdio>

#include "BuiltinBackends.h"
#include "CApp.h"
#include "CommandLine.h"
#include "core/Error.h"

int main(int argc, char** argv) {
    rtgi::demo::DemoOptions options;
    try {
        options = rtgi::demo::parseCommandLine(argc, argv);
    } catch (const rtgi::Error& e) {
        std::fprintf(stderr, "rtgi-demo: %s\n\n%s", e.what(), rtgi::demo::usageText());
        return 2;
    }
    if (options.help) {
        std::fputs(rtgi::demo::usageText(), stdout);
        return 0;
    }
    rtgi::registerBuiltinBackends();
    rtgi::demo::CApp app(options);
    return app.run(options.app);
}
