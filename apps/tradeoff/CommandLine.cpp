#include "CommandLine.h"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "MachineLoad.h"
#include "ProgramOptions.h"

namespace fs = std::filesystem;

namespace rtgi::tradeoff {

namespace {

// A path as a report prints it: inside the working folder, relative to it, so a committed
// report does not carry the machine's folders.
std::string shownPath(const std::string& arg) {
    if (const fs::path p(arg); p.is_absolute())
        if (const fs::path r = p.lexically_relative(fs::current_path()); !r.empty() && *r.begin() != "..") return r.string();
    return arg;
}

} // namespace

std::optional<int> parse(int argc, char** argv, Options& o) {
    // The views file of the source tree the tool was built from.
    if (o.viewsFile.empty()) o.viewsFile = RTGI_TRADEOFF_VIEWS;
    for (int i = 0; i < argc; ++i) o.command += (i ? " " : "") + shownPath(argv[i]);
    CLI::App app{"Sweeps every AO method and setting over fixed views of Sponza, Sibenik and a Cornell\n"
                 "box, timing each on the GPU and comparing it with a ray-traced reference and with the\n"
                 "screen-space limit (what the G-buffer alone can give).",
                 "rtgi-tradeoff"};
    cli::setUp(app);
    app.footer("exit codes: 0 done, 1 failure, 2 bad command line");
    CLI::Option* out = app.add_option("--out", o.out, "output folder (tradeoff.md/.json/.png, fitted-defaults.json, heatmaps/); required unless --compare")
                           ->type_name("DIR");
    // --size and --target-size: WxH into a width and a height.
    auto addSize = [&](const char* name, int& width, int& height, const char* help) {
        app.add_option_function<std::string>(
               name,
               [&width, &height](const std::string& s) {
                   const auto size = cli::toSize(s);
                   width = int(size.width), height = int(size.height);
               },
               help)
            ->check(cli::sizeWxH(8, 4096))
            ->type_name("WxH");
    };
    addSize("--size", o.width, o.height, "render size (default 256x256; the reference costs per pixel)");
    addSize("--target-size", o.targetWidth, o.targetHeight,
            "size of the target cells: each method's best setting on the test views at r1 (default 512x512)");
    app.add_option("--backend", o.backend, "the renderer's backend: gl (default) or vulkan; the reference and limits are the same")
        ->check(CLI::IsMember({"gl", "vulkan"}))
        ->type_name("NAME");
    app.add_option_function<std::string>(
           "--scenes",
           [&](const std::string& list) {
               o.scenes.clear();
               std::stringstream ss(list);
               for (std::string s; std::getline(ss, s, ',');)
                   if (!s.empty()) o.scenes.push_back(s);
           },
           "comma-separated: sponza,sibenik,cornell (default all)")
        ->check(CLI::Validator(
            [](std::string& list) { return list.find_first_not_of(',') == std::string::npos ? "is empty" : ""; }, "",
            "scene list"))
        ->type_name("LIST");
    app.add_option("--views", o.views, "first N views of each scene (default all in the views file)")
        ->check(cli::atLeast(1))
        ->type_name("N");
    app.add_flag("--quick", o.quick, "middle radius only, a coarse parameter fit, fewer frames, no target cells, short temporal table");
    CLI::Option* fitOnly = app.add_flag("--fit-only", o.fitOnly, "integrate and fit only: write fitted-defaults.json and stop");
    CLI::Option* integrateOnly =
        app.add_flag("--integrate-only", o.integrateOnly, "fill the cache (references and limits of every view and target cell) and stop")
            ->excludes(fitOnly);
    app.add_flag("--layers-only", o.layersOnly,
                 "integrate, then only the screen-space limit with a second layer and a guard band (DIR/layers.md), and stop")
        ->excludes(fitOnly)
        ->excludes(integrateOnly);
    app.add_flag("--allow-load", o.allowLoad, std::string("a full run (not --quick, --fit-only, --integrate-only, --layers-only): ") + cli::kAllowLoadHelp);
    app.add_option("--cache", o.cacheDir, "reference and screen-space limit cache (default DIR/cache)")->type_name("DIR");
    CLI::Option* baseline =
        app.add_option("--baseline", o.baseline,
                       "an earlier run's tradeoff.json: report how every PSNR moved against it (refused if its --frames, --warmup or radii differ)")
            ->excludes(fitOnly)
            ->excludes(integrateOnly)
            ->type_name("FILE");
    app.add_option("--compare", o.compare,
                   "a finished run's tradeoff.json: compare it with --baseline, print the comparison and stop (renders nothing)")
        ->needs(baseline)
        ->excludes(out)
        ->type_name("FILE");
    app.add_option("--threads", o.threads, "reference threads (default 0 = all)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--min-rays", o.minRays, "reference rays per batch (default 256)")->type_name("N");
    app.add_option("--max-rays", o.maxRays, "reference rays at most per pixel (default 1024)")->type_name("N");
    app.add_option("--limit-rays", o.limitRays, "screen-space limit: the first N of each pixel's reference rays (default 256; 0 = all)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--target-error", o.targetError, "reference per-pixel standard error goal (default 0.01)")
        ->check(cli::positive())
        ->type_name("E");
    app.add_option("--warmup", o.warmup, "frames before timing (default 3)")
        ->check(cli::atLeast(0))
        ->type_name("N");
    app.add_option("--frames", o.frames, "timed frames, min/median/max reported (default 7)")
        ->check(cli::atLeast(1))
        ->type_name("N");
    app.add_option("--views-file", o.viewsFile, "camera views and their fit/test split (default apps/tradeoff/views.json)")
        ->type_name("FILE");
    app.add_option("--scenes-dir", o.scenesDir, "scene folder (default $RTGI_SCENES or ../shared/scenes)")
        ->type_name("DIR");
    auto check = [&] {
        if (o.out.empty() && o.compare.empty()) cli::usageError("--out is required (or --compare with --baseline)");
        if (o.minRays < 1 || o.maxRays < o.minRays || o.maxRays > 65535)
            cli::usageError("need 1 <= --min-rays <= --max-rays <= 65535");
    };
    if (auto exit = cli::parse(app, argc, argv, check)) return exit;
    if (o.quick) {
        o.warmup = std::min(o.warmup, 2);
        o.frames = std::min(o.frames, 3);
        o.targetWidth = o.targetHeight = 0;
    }
    if (o.scenesDir.empty()) {
        const char* env = std::getenv("RTGI_SCENES");
        o.scenesDir = env && *env ? fs::path(env) : fs::path(RTGI_DEFAULT_SCENES);
    }
    if (o.cacheDir.empty()) o.cacheDir = o.out / "cache";
    // Reports name the runs they compare as the command line does.
    for (fs::path* p : {&o.baseline, &o.compare})
        if (!p->empty()) *p = shownPath(p->string());
    return std::nullopt;
}

} // namespace rtgi::tradeoff
