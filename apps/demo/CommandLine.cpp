#include "CommandLine.h"

#include <charconv>
#include <string_view>

#include "core/Error.h"

namespace rtgi::demo {
namespace {

template <class T>
T number(std::string_view option, std::string_view text) {
    T value{};
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size())
        throw Error(std::string(option) + ": '" + std::string(text) + "' is not a number");
    return value;
}

} // namespace

const char* usageText() {
    return "usage: rtgi-demo [options]\n"
           "\n"
           "Real-time ambient occlusion demo (after Zigo 2008). With a display it opens a window;\n"
           "without one (or with --headless) it renders off-screen, writes a screenshot and\n"
           "prints one line of frame statistics.\n"
           "\n"
           "options:\n"
           "  --headless             render without a window (EGL unless --context says otherwise)\n"
           "  --context NAME         GL context: egl (headless, default), osmesa (headless), glfw (window)\n"
           "  --size WxH             frame size in pixels (default 1280x720)\n"
           "  --frames N             render N frames, then exit (headless default 60)\n"
           "  --fixed-step SECONDS   scene time per frame (headless default 1/60): frame N is reproducible\n"
           "  --screenshot FILE      save the last frame; format from the extension (png, jpg, bmp, tga, exr)\n"
           "  --backend NAME         rendering backend: gl (default) or null (draws nothing)\n"
           "  --quiet                no statistics line\n"
           "  --help                 this text\n"
           "\n"
           "keys (window): Esc quits.\n";
}

DemoOptions parseCommandLine(int argc, char** argv) {
    DemoOptions o;
    o.app.title = "rtgi-demo";
    for (int i = 1; i < argc; ++i) {
        std::string_view a = argv[i];
        auto value = [&]() -> std::string_view {
            if (i + 1 >= argc) throw Error(std::string(a) + " needs a value");
            return argv[++i];
        };
        if (a == "--help" || a == "-h") o.help = true;
        else if (a == "--headless") o.app.headless = true;
        else if (a == "--quiet") o.app.quiet = true;
        else if (a == "--context") {
            std::string_view c = value();
            if (c != "egl" && c != "osmesa" && c != "glfw") throw Error("--context: '" + std::string(c) + "' is not egl, osmesa or glfw");
            o.app.context = std::string(c);
        } else if (a == "--backend") o.app.backend = std::string(value());
        else if (a == "--size") {
            std::string_view s = value();
            auto x = s.find('x');
            if (x == std::string_view::npos) throw Error("--size: expected WxH, got '" + std::string(s) + "'");
            o.app.width = number<std::uint32_t>("--size", s.substr(0, x));
            o.app.height = number<std::uint32_t>("--size", s.substr(x + 1));
            if (o.app.width < 1 || o.app.height < 1 || o.app.width > 16384 || o.app.height > 16384)
                throw Error("--size: each side must be 1 to 16384 pixels");
        } else if (a == "--frames") {
            o.app.frames = number<std::uint64_t>("--frames", value());
            if (o.app.frames == 0) throw Error("--frames: must be at least 1");
        } else if (a == "--fixed-step") {
            o.app.fixedStep = number<double>("--fixed-step", value());
            if (!(o.app.fixedStep > 0 && o.app.fixedStep < 10)) throw Error("--fixed-step: must be in (0, 10) seconds");
        } else if (a == "--screenshot") o.app.screenshot = std::string(value());
        else throw Error("unknown option '" + std::string(a) + "' (see --help)");
    }
    return o;
}

} // namespace rtgi::demo
