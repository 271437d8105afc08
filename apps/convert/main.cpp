// rtgi-convert: inspect (and, in a later issue, convert) models.
//
//     rtgi-convert --info scenes/sponza/sponza.obj
//     rtgi-convert --info faerie.md2 --json
//
// Exit codes: 0 ok, 1 bad input (the message names the file and the place), 2 usage.
// Each mode is one function taking the parsed arguments; conversion will be another.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "ModelInfo.h"
#include "core/Error.h"
#include "model/ModelFactory.h"

namespace {

constexpr int kOk = 0, kBadInput = 1, kUsage = 2;

const char* kHelp =
    "usage: rtgi-convert --info FILE [--json]\n"
    "\n"
    "  --info FILE   print format, meshes, triangles, vertices, materials, frames,\n"
    "                animations and bounds of a 3DS, OBJ or MD2 model\n"
    "  --json        print one JSON object instead of text\n"
    "  --help        this text\n"
    "\n"
    "exit codes: 0 ok, 1 bad input, 2 usage\n";

struct Args {
    enum class Mode { None, Info, Help } mode = Mode::None;
    std::string input;
    bool json = false;
};

int usage(const std::string& why) {
    std::fprintf(stderr, "rtgi-convert: %s\n%s", why.c_str(), kHelp);
    return kUsage;
}

int runInfo(const Args& a) {
    rtgi::C3DModel m = rtgi::loadModel(a.input);
    std::string out = a.json ? rtgi::convert::infoJson(m) : rtgi::convert::infoText(m);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return kOk;
}

} // namespace

int main(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        std::string s = argv[i];
        if (s == "--help" || s == "-h") a.mode = Args::Mode::Help;
        else if (s == "--json") a.json = true;
        else if (s == "--info") {
            if (i + 1 >= argc) return usage("--info needs a file");
            if (a.mode == Args::Mode::Info) return usage("--info given twice");
            if (a.mode != Args::Mode::Help) a.mode = Args::Mode::Info;
            a.input = argv[++i];
        } else return usage("unknown argument '" + s + "'");
    }
    if (a.mode == Args::Mode::Help) {
        std::fputs(kHelp, stdout);
        return kOk;
    }
    if (a.mode == Args::Mode::None) return usage("nothing to do");
    try {
        return runInfo(a);
    } catch (const rtgi::Error& e) {
        std::fprintf(stderr, "rtgi-convert: error: %s\n", e.what());
        return kBadInput;
    } catch (const std::bad_alloc&) {
        std::fprintf(stderr, "rtgi-convert: error: %s: out of memory\n", a.input.c_str());
        return kBadInput;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rtgi-convert: error: %s: %s\n", a.input.c_str(), e.what());
        return kBadInput;
    }
}
