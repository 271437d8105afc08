#include "CommandLine.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"
#include "gl/GLBackend.h"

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

// The AO techniques' own options, one line each from their parameter tables.
std::string techniqueOptionsText() {
    std::string out;
    for (const ao::ParameterSpec* p : ao::parameterTable()) {
        std::string option = "  --" + std::string(p->key) + " " +
                             (p->kind == ao::ParameterKind::Choice ? ao::choiceList(*p, "|", "|") : std::string("X"));
        option.resize(std::max<std::size_t>(option.size() + 1, 25), ' ');
        out += option + std::string(p->help) + "\n";
    }
    return out;
}

} // namespace

const char* usageText() {
    static const std::string text = std::string("usage: rtgi-demo [options]\n"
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
           "  --screenshot-dir DIR   where F12 / P save rtgi-YYYYMMDD-HHMMSS-mmm.png (default: .)\n"
           "  --verify-screenshot    re-read every saved frame and compare it with the framebuffer\n"
           "  --script FILE          replay recorded input: '<frame> key <Name> down|up', '<frame> mouse DX DY',\n"
           "                         '<frame> button left|right down|up', '<frame> screenshot FILE'\n"
           "  --overlay | --no-overlay   text overlay (fps, pass times, settings); default on in a window\n"
           "  --print-camera         print the final camera pose (eye, target)\n"
           "  --print-overlay-box    print the overlay's pixel rectangle\n"
           "  --print-paths          print where shaders, fonts and scenes were found\n"
           "  --wait-reference       the frame after F9 waits until the reference AO is done (scripts, tests)\n"
           "  --backend NAME         rendering backend: gl (default) or null (draws nothing)\n"
           "\n"
           "scene and camera:\n"
           "  --scene FILE           a scene file (.json, see scenes/) or a 3DS, OBJ or MD2 model instead of\n"
           "                         the built-in scene; looked up as given, then along the data path\n"
           "  --data DIR             data folder searched for scene and model files (repeatable); then\n"
           "                         $RTGI_DATA (colon-separated), ../shared/scenes, <prefix>/share/rtgi/scenes\n"
           "  --camera EX,EY,EZ,TX,TY,TZ   eye and target (default: the file's camera, or a view from its bounds)\n"
           "\n"
           "ambient occlusion (all also change at run time):\n"
           "  --method M             ") + ao::methodNameList(" | ") + " (default ssao)\n" +
           "  --samples N            samples (SSAO) or gathered pixels (HAAO), 1..256 (default 16)\n"
           "  --radius R             AO radius in scene units (default 1, or 3% of a loaded scene's size)\n"
           "  --strength S           occlusion multiplier (default 1)\n"
           "  --blur | --no-blur     two-pass depth-aware Gaussian blur of the AO (default on)\n" +
           techniqueOptionsText() +
           "  --precision P          G-buffer normals fp16 (default) or fp32\n"
           "  --ao-resolution R      full (default) or half\n"
           "  --ao-all-light         AO attenuates direct light too, not only ambient\n"
           "  --view V               final (default) | ao | normals | depth | albedo\n"
           "  --ao-out FILE          also write the occlusion buffer alone (EXR: float; PNG: 16-bit)\n"
           "  --instances N          MD2 model file: a grid of N animated instances, phases and animations varied\n"
           "  --animation NAME       MD2 model file: the animation to play (default stand, or the first)\n"
           "  --cpu-animation        MD2: interpolate keyframes on the CPU (reference path) instead of the GPU\n"
           "  --quiet                no statistics line\n"
           "  --help                 this text\n"
           "\n"
           "keys (window; F1 shows them too):\n"
           "  W A S D move, E/Space up, Q/C down, Shift faster, Ctrl slower; right mouse button: look\n"
           "  M mouse look always on/off; Home or R reset the view; Esc quit\n"
           "  Tab select the next object or light; arrows or I J K L move it, PageUp/PageDown up/down\n"
           "  F3 AO method, -/+ samples /2 x2, [ ] radius /1.25 x1.25, , . falloff, G H epsilon,\n"
           "  V B strength, F4 blur, F5 fp16/fp32, F6 full/half resolution, F7 neighbourhood,\n"
           "  F8 AO on all light, 1-5 view (final, ao, normals, depth, albedo)\n"
           "  F9 reference AO of this view in the background (again: cancel), 6 7 view (reference, error)\n"
           "  F1 help, F2 overlay, F12 or P save the frame\n";
    return text.c_str();
}

DemoOptions parseCommandLine(int argc, char** argv) {
    DemoOptions o;
    o.app.title = "rtgi-demo";
    o.app.ao.blur = true;
    ao::AOOverrides& g = o.aoGiven;
    for (int i = 1; i < argc; ++i) {
        std::string_view a = argv[i];
        auto value = [&]() -> std::string_view {
            if (i + 1 >= argc) throw Error(std::string(a) + " needs a value");
            return argv[++i];
        };
        if (a == "--help" || a == "-h") o.help = true;
        else if (a == "--headless") {
            o.app.headless = true;
            if (auto* gl = std::any_cast<gl::GLOptions>(&o.app.backendOptions); gl && gl->context == "glfw")
                throw Error("--headless cannot use the glfw context; use egl or osmesa");
        }
        else if (a == "--quiet") o.app.quiet = true;
        else if (a == "--context") {
            std::string_view c = value();
            if (c != "egl" && c != "osmesa" && c != "glfw") throw Error("--context: '" + std::string(c) + "' is not egl, osmesa or glfw");
            if (c == "glfw" && o.app.headless) throw Error("--headless cannot use the glfw context; use egl or osmesa");
            o.app.backendOptions = gl::GLOptions{.context = std::string(c)};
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
        else if (a == "--scene") o.scene = std::string(value());
        else if (a == "--data") o.dataDirs.emplace_back(value());
        else if (a == "--script") o.app.script = std::string(value());
        else if (a == "--verify-screenshot") o.app.verifyScreenshot = true;
        else if (a == "--screenshot-dir") o.screenshotDir = std::string(value());
        else if (a == "--overlay") o.overlay = true;
        else if (a == "--no-overlay") o.overlay = false;
        else if (a == "--print-camera") o.printCamera = true;
        else if (a == "--print-overlay-box") o.printOverlayBox = true;
        else if (a == "--print-paths") o.printPaths = true;
        else if (a == "--wait-reference") o.waitReference = true;
        else if (a == "--ao-out") o.aoOut = std::string(value());
        else if (a == "--instances") {
            o.instances = number<int>("--instances", value());
            if (o.instances < 1 || o.instances > 4096) throw Error("--instances: must be 1 to 4096");
        } else if (a == "--animation") o.animation = std::string(value());
        else if (a == "--cpu-animation") o.cpuAnimation = true;
        else if (a == "--camera") {
            std::string_view v = value();
            float f[6];
            for (int k = 0; k < 6; ++k) {
                auto comma = v.find(',');
                if ((comma == std::string_view::npos) != (k == 5)) throw Error("--camera: expected six numbers EX,EY,EZ,TX,TY,TZ");
                f[k] = number<float>("--camera", v.substr(0, comma));
                if (!std::isfinite(f[k])) throw Error("--camera: numbers must be finite");
                v = comma == std::string_view::npos ? std::string_view{} : v.substr(comma + 1);
            }
            o.eye = glm::vec3(f[0], f[1], f[2]);
            o.target = glm::vec3(f[3], f[4], f[5]);
        } else if (a == "--method") {
            auto m = ao::methodFromName(value());
            if (!m) throw Error("--method: expected one of " + ao::methodNameList());
            g.method = *m;
        } else if (a == "--samples") {
            g.samples = number<int>("--samples", value());
            if (*g.samples < 1 || *g.samples > 256) throw Error("--samples: must be 1 to 256");
        } else if (a == "--radius") {
            g.radius = number<float>("--radius", value());
            if (!(*g.radius > 0) || !std::isfinite(*g.radius)) throw Error("--radius: must be positive");
        } else if (a == "--strength") {
            g.strength = number<float>("--strength", value());
            if (!(*g.strength >= 0) || !std::isfinite(*g.strength)) throw Error("--strength: must be >= 0");
        } else if (a == "--blur") g.blur = true;
        else if (a == "--no-blur") g.blur = false;
        else if (a == "--ao-all-light") g.aoOnAllLight = true;
        else if (a == "--precision") {
            std::string_view v = value();
            if (v != "fp16" && v != "fp32") throw Error("--precision: expected fp16 or fp32");
            g.fp32 = v == "fp32";
        } else if (a == "--ao-resolution") {
            std::string_view v = value();
            if (v != "full" && v != "half") throw Error("--ao-resolution: expected full or half");
            g.halfResolution = v == "half";
        } else if (a == "--view") {
            std::string_view v = value();
            const std::pair<std::string_view, ao::DebugView> views[] = {{"final", ao::DebugView::Final},
                {"ao", ao::DebugView::AOOnly}, {"normals", ao::DebugView::Normals}, {"depth", ao::DebugView::Depth},
                {"albedo", ao::DebugView::Albedo}};
            bool found = false;
            for (auto& [name, view] : views)
                if (v == name) g.view = view, found = true;
            if (!found) throw Error("--view: expected final, ao, normals, depth or albedo");
        }
        else if (const ao::ParameterSpec* p = a.starts_with("--") ? ao::findParameter(a.substr(2)) : nullptr)
            g.setParameter(*p, value(), std::string(a));   // a technique's own (techniques/)
        else throw Error("unknown option '" + std::string(a) + "' (see --help)");
    }
    g.applyTo(o.app.ao);
    return o;
}

} // namespace rtgi::demo
