#include "CommandLine.h"

#include <cmath>
#include <string_view>

#include "ProgramOptions.h"
#include "ao/techniques/TechniqueRegistry.h"
#include "core/Error.h"
#include "gl/GLBackend.h"

namespace rtgi::demo {
namespace {

const char* kDescription =
    "Real-time ambient occlusion demo (after Zigo 2008). With a display it opens a window;\n"
    "without one (or with --headless) it renders off-screen, writes a screenshot and\n"
    "prints one line of frame statistics.";

const char* kKeys =
    "keys (window; F1 shows them too):\n"
    "  W A S D move, E/Space up, Q/C down, Shift faster, Ctrl slower; right mouse button: look\n"
    "  M mouse look always on/off; Home or R reset the view; Esc quit\n"
    "  Tab select the next object or light; arrows or I J K L move it, PageUp/PageDown up/down\n"
    "  F3 AO method, -/+ samples /2 x2, [ ] radius /1.25 x1.25, , . falloff, G H epsilon,\n"
    "  V B strength, F4 blur, F5 fp16/fp32, F6 full/half resolution, F7 neighbourhood,\n"
    "  F8 AO on all light, F10 denoise, F11 temporal, 1-5 view (final, ao, normals, depth, albedo)\n"
    "  F9 reference AO of this view in the background (again: cancel), 6 7 view (reference, error)\n"
    "  F1 help, F2 overlay, F12 or P save the frame\n";

// --method: the AO techniques by name, from the technique registry.
CLI::Option* addMethodOption(CLI::App& app, std::optional<ao::AOMethod>& method) {
    const std::string names = ao::methodNameList();
    const CLI::Validator known(
        [names](std::string& name) -> std::string {
            return ao::methodFromName(name) ? std::string() : "'" + name + "' is not one of " + names;
        },
        "", "ao method");
    return app
        .add_option_function<std::string>(
            "--method", [&method](const std::string& name) { method = ao::methodFromName(name); },
            "AO technique: " + names + " (default ssao)")
        ->check(known)
        ->type_name("M");
}

// One option per technique parameter (--falloff, --falloff-range, ...), from the registry's
// parameter table: a new technique's parameters reach the command line with no edit here.
// The option is the scene-file key in kebab-case; the camelCase key itself, which once
// leaked onto the command line, is refused with a message that names the new spelling.
void addTechniqueOptions(CLI::App& app, ao::AOOverrides& given, const std::string& group) {
    for (const ao::ParameterSpec* p : ao::parameterTable()) {
        const std::string option = "--" + ao::optionName(p->key);
        std::string names = option;
        if (!p->alias.empty()) names += ",--" + ao::optionName(p->alias);
        const CLI::Validator accepted(
            [p, option](std::string& text) -> std::string {
                ao::AOOverrides scratch;
                try {
                    scratch.setParameter(*p, text, option);
                } catch (const Error& e) {
                    return e.what();
                }
                return {};
            },
            "", std::string(p->key));
        app.add_option_function<std::string>(
               names, [&given, p, option](const std::string& text) { given.setParameter(*p, text, option); },
               std::string(p->help))
            ->check(accepted)
            ->type_name(p->kind == ao::ParameterKind::Choice ? ao::choiceList(*p, "|", "|") : std::string("X"))
            ->group(group);
        if (const std::string old = "--" + std::string(p->key); old != option)
            app.add_option_function<std::string>(
                   old, [old, option](const std::string&) { cli::usageError(old + " is spelled " + option + " now"); }, "")
                ->group("");   // hidden from --help
    }
}

// "EX,EY,EZ,TX,TY,TZ": six finite numbers.
std::optional<std::pair<glm::vec3, glm::vec3>> cameraPose(std::string_view v) {
    float f[6];
    for (int k = 0; k < 6; ++k) {
        const auto comma = v.find(',');
        if ((comma == std::string_view::npos) != (k == 5)) return std::nullopt;
        if (!CLI::detail::lexical_cast(std::string(v.substr(0, comma)), f[k]) || !std::isfinite(f[k])) return std::nullopt;
        v = comma == std::string_view::npos ? std::string_view{} : v.substr(comma + 1);
    }
    return std::pair{glm::vec3(f[0], f[1], f[2]), glm::vec3(f[3], f[4], f[5])};
}

} // namespace

std::optional<int> parseCommandLine(int argc, char** argv, DemoOptions& o) {
    o.app.title = "rtgi-demo";
    o.ao = ao::defaultSettings(o.ao.method);   // the method's fitted strength
    o.ao.blur = true;
    ao::AOOverrides& g = o.aoGiven;

    CLI::App app{kDescription, "rtgi-demo"};
    cli::setUp(app);
    app.footer(kKeys);

    app.add_flag("--headless", o.app.headless, "render without a window (EGL unless --context says otherwise)");
    cli::addChoice<std::string>(app, "--context", {{"egl", "egl"}, {"osmesa", "osmesa"}, {"glfw", "glfw"}},
                                [&](const std::string& c) { o.app.backendOptions = gl::GLOptions{.context = c}; },
                                "GL context: egl (headless, default), osmesa (headless), glfw (window)")
        ->type_name("NAME");
    cli::addSizeOption(app, "--size", o.app.width, o.app.height, "frame size in pixels (default 1280x720)");
    app.add_option("--frames", o.app.frames, "render N frames, then exit (headless default 60)")
        ->check(cli::atLeast(1))
        ->type_name("N");
    app.add_option("--fixed-step", o.app.fixedStep, "scene time per frame (headless default 1/60): frame N is reproducible")
        ->check(cli::number([](double v) { return v > 0 && v < 10; }, "in (0, 10) seconds"))
        ->type_name("SECONDS");
    app.add_option("--screenshot", o.app.screenshot, "save the last frame; format from the extension (png, jpg, bmp, tga, exr)")
        ->type_name("FILE");
    app.add_option("--screenshot-dir", o.screenshotDir, "where F12 / P save rtgi-YYYYMMDD-HHMMSS-mmm.png (default: .)")
        ->type_name("DIR");
    app.add_flag("--verify-screenshot", o.app.verifyScreenshot, "re-read every saved frame and compare it with the framebuffer");
    app.add_option("--script", o.app.script,
                   "replay recorded input: '<frame> key <Name> down|up', '<frame> mouse DX DY',\n"
                   "'<frame> button left|right down|up', '<frame> screenshot FILE'")
        ->type_name("FILE");
    app.add_flag_function(
        "--overlay,!--no-overlay", [&](std::int64_t n) { o.overlay = n > 0; },
        "text overlay (fps, pass times, settings); default on in a window")
        ->take_last();
    app.add_flag("--print-camera", o.printCamera, "print the final camera pose (eye, target)");
    app.add_flag("--print-overlay-box", o.printOverlayBox, "print the overlay's pixel rectangle");
    app.add_flag("--print-paths", o.printPaths, "print where shaders, fonts and scenes were found");
    app.add_flag("--wait-reference", o.waitReference, "the frame after F9 waits until the reference AO is done (scripts, tests)");
    app.add_option("--backend", o.app.backend,
                   "rendering backend: gl (default), null (draws nothing) or vulkan (headless; where built)")
        ->type_name("NAME");
    app.add_flag("--quiet", o.app.quiet, "no statistics line");
    cli::addOptional(app, "--render-scale", o.renderScale,
                     "render the 3D frame at S x the window's size, upscaled to it (0.25..1; default: 1 headless,\n"
                     "chosen by --target-fps in a window)")
        ->check(cli::number([](double v) { return v >= 0.25 && v <= 1; }, "in [0.25, 1]"))
        ->type_name("S");
    cli::addOptional(app, "--target-fps", o.targetFps,
                     "choose the render scale every few frames to hold F fps (0: off; default 30 in a window,\n"
                     "off headless and in benchmarks, so measured numbers stay comparable)")
        ->check(cli::number([](double v) { return v >= 0 && v <= 1000; }, "in [0, 1000]"))
        ->type_name("F");
    app.add_flag("--print-render-scale", o.printRenderScale, "print each frame's render scale and time");

    const char* scene = "scene and camera";
    app.add_option("--scene", o.scene,
                   "a scene file (.json, see scenes/) or a 3DS, OBJ or MD2 model instead of the built-in\n"
                   "scene; looked up as given, then along the data path")
        ->type_name("FILE")
        ->group(scene);
    app.add_option("--data", o.dataDirs,
                   "data folder searched for scene and model files (repeatable); then $RTGI_DATA\n"
                   "(colon-separated), ../shared/scenes, <prefix>/share/rtgi/scenes")
        ->take_all()
        ->allow_extra_args(false)
        ->type_name("DIR")
        ->group(scene);
    app.add_option_function<std::string>(
           "--camera",
           [&](const std::string& v) {
               const auto pose = cameraPose(v);
               o.eye = pose->first, o.target = pose->second;
           },
           "eye and target (default: the file's camera, or a view from its bounds)")
        ->check(CLI::Validator(
            [](std::string& v) { return cameraPose(v) ? std::string() : "expected six finite numbers EX,EY,EZ,TX,TY,TZ"; },
            "", "camera"))
        ->type_name("EX,EY,EZ,TX,TY,TZ")
        ->group(scene);
    app.add_option("--instances", o.instances, "MD2 model file: a grid of N animated instances, phases and animations varied")
        ->check(CLI::Range(1, 4096))
        ->type_name("N")
        ->group(scene);
    app.add_option("--animation", o.animation, "MD2 model file: the animation to play (default stand, or the first)")
        ->type_name("NAME")
        ->group(scene);
    app.add_flag("--cpu-animation", o.cpuAnimation, "MD2: interpolate keyframes on the CPU (reference path) instead of the GPU")
        ->group(scene);

    const char* aoGroup = "ambient occlusion (all also change at run time)";
    addMethodOption(app, g.method)->group(aoGroup);
    cli::addOptional(app, "--samples", g.samples, "samples (SSAO), gathered pixels (HAAO) or depth samples (GTAO, bitmask: slices x 2 sides x steps), 1..256 (default 16)")
        ->check(CLI::Range(1, 256))
        ->type_name("N")
        ->group(aoGroup);
    cli::addOptional(app, "--radius", g.radius, "AO radius in scene units (default 1, or 3% of a loaded scene's size)")
        ->check(cli::positive())
        ->type_name("R")
        ->group(aoGroup);
    cli::addOptional(app, "--strength", g.strength, "occlusion multiplier (default: the method's fitted strength)")
        ->check(cli::nonNegative())
        ->type_name("S")
        ->group(aoGroup);
    app.add_flag_function(
           "--blur,!--no-blur", [&](std::int64_t n) { g.blur = n > 0; },
           "two-pass depth-aware Gaussian blur of the AO (default on)")
        ->take_last()
        ->group(aoGroup);
    cli::addChoice<bool>(app, "--denoise", {{"on", true}, {"off", false}}, [&](bool on) { g.denoise = on; },
                         "edge-aware denoise of the AO: on or off (default: the method's)")
        ->type_name("on|off")
        ->group(aoGroup);
    cli::addChoice<bool>(app, "--temporal", {{"on", true}, {"off", false}}, [&](bool on) { g.temporal = on; },
                         "temporal accumulation of the AO over frames: on or off (default: the method's)")
        ->type_name("on|off")
        ->group(aoGroup);
    addTechniqueOptions(app, g, aoGroup);
    cli::addChoice<bool>(app, "--precision", {{"fp16", false}, {"fp32", true}}, [&](bool fp32) { g.fp32 = fp32; },
                         "G-buffer normals fp16 (default) or fp32")
        ->type_name("P")
        ->group(aoGroup);
    cli::addChoice<bool>(app, "--ao-resolution", {{"full", false}, {"half", true}}, [&](bool half) { g.halfResolution = half; },
                         "full (default) or half")
        ->type_name("R")
        ->group(aoGroup);
    app.add_flag_function("--ao-all-light", [&](std::int64_t) { g.aoOnAllLight = true; },
                          "AO attenuates direct light too, not only ambient")
        ->group(aoGroup);
    app.add_flag_function("--multi-bounce", [&](std::int64_t) { g.multiBounce = true; },
                          "the composite brightens AO by GTAO's multi-bounce fit to the albedo")
        ->group(aoGroup);
    cli::addChoice<ao::DebugView>(app, "--view", ao::debugViewNames(), [&](ao::DebugView v) { g.view = v; },
                                  "final (default) | ao | normals | depth | albedo | bent (GTAO/bitmask with --bent-normals on)")
        ->type_name("V")
        ->group(aoGroup);
    app.add_option("--ao-out", o.aoOut, "also write the occlusion buffer alone (EXR: float; PNG: 16-bit)")
        ->type_name("FILE")
        ->group(aoGroup);

    const auto headlessNeedsHeadlessContext = [&] {
        const auto* gl = std::any_cast<gl::GLOptions>(&o.app.backendOptions);
        if (o.app.headless && gl && gl->context == "glfw")
            cli::usageError("--headless cannot use the glfw context; use egl or osmesa");
    };
    if (auto exit = cli::parse(app, argc, argv, headlessNeedsHeadlessContext)) return exit;
    g.applyTo(o.ao);
    return std::nullopt;
}

} // namespace rtgi::demo
