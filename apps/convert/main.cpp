// rtgi-convert: inspect and convert models.
//
//     rtgi-convert --info [--json] scenes/sponza/sponza.obj      (options in any order)
//     rtgi-convert sibenik.3DS out/sibenik.obj --up y --copy-textures
//     rtgi-convert sponza.obj sponza.ply
//     rtgi-convert sydney.md2 sydney.obj --frame 10
//     rtgi-convert sydney.md2 run.obj --animation run        # run_000.obj ... one run.mtl
//     rtgi-convert sibenik.3DS out/sibenik.json              # sibenik.obj + .mtl + scene
//
// Exit codes: 0 ok, 1 bad input or refused (the message names the file and the place),
// 2 usage. Output is all-or-nothing (AtomicOutput.h): temporaries beside the outputs,
// renamed into place only when every file is complete.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ModelInfo.h"
#include "ProgramOptions.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/MeshProcessing.h"
#include "model/ModelFactory.h"
#include "model/export/AtomicOutput.h"
#include "model/export/ModelExport.h"
#include "model/export/Processing.h"
#include "model/export/RawWriter.h"
#include "model/export/SceneWriter.h"

namespace {

namespace fs = std::filesystem;
constexpr int kOk = 0, kBadInput = 1;   // and rtgi::cli::kUsageExit (2) for a bad command line

// The format lists come from the format registry (model/ModelFormat.h).
const std::string kDescription = std::string(
    "rtgi-convert --info FILE [--json]: what the model holds\n"
    "rtgi-convert IN OUT [options]: convert IN to OUT\n"
    "\n"
    "Reads ") + rtgi::formatLabels() + " (OBJ with its MTL).\n"
    "Writes " + rtgi::writtenLabels() + ", chosen by OUT's extension (OBJ with an MTL of the same name), or\n"
    "JSON: an rtgi-demo scene file with the geometry beside it as OUT.obj + OUT.mtl, the\n"
    "first camera as the start pose (vertical fov from the lens on a 36x24 mm frame) and\n"
    "the lights as point lights; the model is made Y-up (the demo's up) unless --up z.";

const char* kFooter =
    "The input is never overwritten. An interrupted run leaves existing outputs intact;\n"
    "after SIGKILL, temporaries named .OUT.tmp-PID.EXT may remain beside OUT.\n"
    "\n"
    "exit codes: 0 ok, 1 bad input or refused, 2 usage\n";

struct Args {
    enum class Mode { None, Info, Convert } mode = Mode::None;
    std::string input, output;
    bool json = false;
    long frame = -1;
    bool allFrames = false;
    std::string animation;
    float scale = 1.0f;
    char up = 0, fromUp = 0;
    bool recomputeNormals = false, mergeMeshes = false, dropDegenerate = false, copyTextures = false;
    float weld = -1.0f;
    bool ascii = false, strict = false, force = false, quiet = false, fsync = false;
};

// A progress bar on stderr, drawn only on a terminal and only once the work has taken a
// second (short conversions print nothing).
class Progress {
public:
    explicit Progress(bool enabled) : enabled_(enabled && ::isatty(2)) {
        if (enabled_) thread_ = std::thread([this] { loop(); });
    }
    ~Progress() { finish(); }
    void phase(const std::string& what) {
        std::lock_guard lock(mutex_);
        what_ = what;
        fraction.store(0.0f);
    }
    void finish() {
        if (!thread_.joinable()) return;
        stop_.store(true);
        thread_.join();
        if (drawn_) std::fputs("\r\033[K", stderr);
    }
    std::atomic<float> fraction{0.0f};

private:
    void loop() {
        const auto start = std::chrono::steady_clock::now();
        while (!stop_.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            if (stop_.load() || std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) continue;
            float f = std::fmin(1.0f, std::fmax(0.0f, fraction.load()));
            std::string what;
            {
                std::lock_guard lock(mutex_);
                what = what_;
            }
            const int width = 30, fill = int(f * width + 0.5f);
            std::fprintf(stderr, "\r[%s%s] %3d%% %s\033[K", std::string(std::size_t(fill), '#').c_str(),
                         std::string(std::size_t(width - fill), '.').c_str(), int(f * 100.0f + 0.5f), what.c_str());
            std::fflush(stderr);
            drawn_ = true;
        }
    }
    bool enabled_;
    std::thread thread_;
    std::atomic<bool> stop_{false};
    std::mutex mutex_;
    std::string what_;
    bool drawn_ = false;
};

int runInfo(const Args& a) {
    rtgi::C3DModel m = rtgi::loadModel(a.input);
    std::string out = a.json ? rtgi::convert::infoJson(m) : rtgi::convert::infoText(m);
    std::fwrite(out.data(), 1, out.size(), stdout);
    return kOk;
}

// Refusal: an input to be overwritten, or an output present without --force.
struct Refused : rtgi::Error {
    using rtgi::Error::Error;
};

void refuseInputOverwrite(const fs::path& in, const fs::path& out) {
    std::error_code ec;
    if (fs::exists(out, ec) && fs::equivalent(in, out, ec))
        throw Refused(out.string(), "is the input file; refusing to overwrite it");
}

fs::path sequencePath(const fs::path& out, std::size_t i) {
    char num[32];
    std::snprintf(num, sizeof num, "_%03zu", i);
    fs::path p = out;
    p.replace_filename(out.stem().string() + num + out.extension().string());
    return p;
}

void warn(const Args& a, const std::string& s) {
    if (!a.quiet) std::fprintf(stderr, "rtgi-convert: warning: %s\n", s.c_str());
}

bool gQuiet = false;
void quietLog(rtgi::LogLevel level, std::string_view m) {
    if (level == rtgi::LogLevel::Error || (level == rtgi::LogLevel::Warning && !gQuiet)) std::fprintf(stderr, "rtgi-convert: %.*s\n", int(m.size()), m.data());
}

// Copies `from` into `tmp`; rtgi::Error on failure.
void copyFile(const fs::path& from, const fs::path& tmp) {
    std::error_code ec;
    fs::copy_file(from, tmp, fs::copy_options::overwrite_existing, ec);
    if (ec) throw rtgi::Error(from.string(), "cannot copy texture: " + ec.message());
}

bool sameBytes(const fs::path& a, const fs::path& b) {
    std::error_code ec;
    if (fs::file_size(a, ec) != fs::file_size(b, ec) || ec) return false;
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    std::vector<char> ba(1 << 16), bb(1 << 16);
    while (fa && fb) {
        fa.read(ba.data(), std::streamsize(ba.size()));
        fb.read(bb.data(), std::streamsize(bb.size()));
        if (fa.gcount() != fb.gcount() || std::memcmp(ba.data(), bb.data(), std::size_t(fa.gcount())) != 0) return false;
    }
    return true;
}

int runConvert(const Args& a) {
    const fs::path in = a.input, out = a.output;
    const auto target = rtgi::outputTargetFor(out);
    // A scene JSON writes its geometry as OBJ + MTL beside it, under the JSON's name.
    const bool scene = target->scene;
    const rtgi::ModelFormat format = target->format;
    fs::path geometry = out;
    if (scene) geometry.replace_extension(".obj");
    std::error_code ec;
    if (!fs::exists(in, ec)) throw rtgi::Error(in.string(), "cannot open file");
    refuseInputOverwrite(in, out);
    const bool sequence = a.allFrames || (!a.animation.empty() && a.frame < 0);
    if (!sequence && !a.force && fs::exists(out, ec))
        throw Refused(out.string(), "exists; use --force to replace it");

    Progress progress(!a.quiet);
    progress.phase("reading " + in.filename().string());
    rtgi::LoadOptions lo;
    lo.progress = &progress.fraction;
    rtgi::C3DModel m = rtgi::loadModel(in, lo);
    if (m.triangleCount() == 0) throw rtgi::Error(in.string(), "no triangles: nothing to convert");

    // Which frames to write.
    std::vector<std::size_t> frames;
    const std::size_t frameCount = m.frameCount();
    std::size_t first = 0, count = frameCount;
    if (!a.animation.empty()) {
        const rtgi::Animation* found = nullptr;
        for (const auto& an : m.animations) if (an.name == a.animation) found = &an;
        if (!found) {
            std::string names;
            for (const auto& an : m.animations) names += (names.empty() ? "" : ", ") + an.name;
            throw rtgi::Error(in.string(), "no animation named '" + a.animation + "'; the model has " +
                                               (names.empty() ? std::string("none") : names));
        }
        first = std::size_t(found->first);
        count = std::size_t(found->count);
    }
    if (a.frame >= 0) {
        if (std::size_t(a.frame) >= count)
            throw rtgi::Error(in.string(), "frame " + std::to_string(a.frame) + " out of range (" +
                                               (a.animation.empty() ? "the model" : "animation " + a.animation) +
                                               " has " + std::to_string(count) + " frames)");
        frames.push_back(first + std::size_t(a.frame));
    } else if (sequence) {
        for (std::size_t i = 0; i < count; ++i) frames.push_back(first + i);
    } else {
        frames.push_back(0);
    }
    const bool droppedFrames = !sequence && a.frame < 0 && frameCount > 1;

    // Output names: sequences put the frame number before the extension.
    std::vector<fs::path> finals;
    for (std::size_t i = 0; i < frames.size(); ++i) finals.push_back(sequence ? sequencePath(geometry, i) : geometry);
    fs::path mtl;
    if (format == rtgi::ModelFormat::Obj) { mtl = geometry; mtl.replace_extension(".mtl"); }
    std::vector<fs::path> all = finals;
    if (!mtl.empty()) all.push_back(mtl);
    if (scene) all.push_back(out);
    for (const auto& f : all) {
        refuseInputOverwrite(in, f);
        if (!a.force && fs::exists(f, ec)) throw Refused(f.string(), "exists; use --force to replace it");
    }

    // A static model is converted in place (no copy); keyframed ones decode each frame.
    // A scene is Y-up (the demo's world) unless told otherwise.
    const char up = a.up ? a.up : scene ? 'y' : 0;
    auto process = [&](std::size_t frame) {
        rtgi::C3DModel f = m.keyframes ? rtgi::md2Frame(m, frame) : std::move(m);
        if (a.scale != 1.0f) rtgi::scaleModel(f, a.scale);
        if (up) {
            rtgi::Axis from = a.fromUp ? (a.fromUp == 'y' ? rtgi::Axis::Y : rtgi::Axis::Z) : rtgi::conventionalUp(f.format);
            rtgi::changeUpAxis(f, from, up == 'y' ? rtgi::Axis::Y : rtgi::Axis::Z);
        }
        if (a.weld >= 0.0f) rtgi::weldVerticesWithin(f, a.weld);
        if (a.dropDegenerate) rtgi::dropDegenerateTriangles(f);
        if (a.mergeMeshes) rtgi::mergeMeshesByMaterial(f);
        if (a.recomputeNormals) rtgi::recomputeNormals(f);
        return f;
    };

    // What the target cannot hold, decided on the first frame (all frames share it).
    rtgi::C3DModel firstModel = process(frames[0]);
    auto dropped = rtgi::droppedBy(firstModel, *target);
    if (droppedFrames)
        dropped.push_back(std::to_string(frameCount - 1) + " animation frames after frame 0 (use --frame N or --all-frames)");
    if (!dropped.empty()) {
        std::string list;
        for (const auto& d : dropped) list += "\n  - " + d;
        if (a.strict)
            throw Refused(out.string(), rtgi::toString(*target) +
                                            " cannot hold these (--strict, nothing written):" + list);
        warn(a, out.string() + ": " + rtgi::toString(*target) + " cannot hold these, dropped:" + list);
    }
    if (a.dropDegenerate && firstModel.triangleCount() == 0)
        throw rtgi::Error(in.string(), "no triangles left after --drop-degenerate");

    rtgi::AtomicOutput output;
    rtgi::ObjTextures tex;
    if (format == rtgi::ModelFormat::Obj) {
        tex = rtgi::planObjTextures(firstModel, geometry.parent_path(), a.copyTextures);
        for (const auto& n : tex.notFound) warn(a, in.string() + ": texture '" + n + "' not found; referenced as named");
        rtgi::writeMtl(firstModel, tex, output.add(mtl));
        for (const auto& c : tex.copies) {
            if (fs::exists(c.to, ec) && (fs::equivalent(c.from, c.to, ec) || sameBytes(c.from, c.to))) continue;
            if (fs::exists(c.to, ec) && !a.force)
                throw Refused(c.to.string(), "exists and differs from the texture " + c.from.string() +
                                                 "; use --force to replace it");
            copyFile(c.from, output.add(c.to));
        }
    }
    // What the scene file needs of the model, taken before the last frame is moved out.
    std::optional<std::string> sceneText;
    if (scene) {
        rtgi::SceneJsonOptions so;
        so.modelPath = geometry.filename().string();
        so.modelName = in.stem().string();
        so.modelZUp = up == 'z';
        sceneText = rtgi::sceneJson(firstModel, so);
    }
    for (std::size_t i = 0; i < frames.size(); ++i) {
        progress.phase("writing " + finals[i].filename().string() +
                       (frames.size() > 1 ? " (" + std::to_string(i + 1) + "/" + std::to_string(frames.size()) + ")" : ""));
        rtgi::C3DModel f = i == 0 ? std::move(firstModel) : process(frames[i]);
        const fs::path tmp = output.add(finals[i]);
        if (format == rtgi::ModelFormat::Obj)
            rtgi::writeObj(f, mtl.filename().string(), tmp, &progress.fraction);
        else
            rtgi::writeMeshFile(f, format, !a.ascii, tmp, &progress.fraction);
    }
    // Added last, so the scene is never in place without the OBJ it names.
    if (sceneText) {
        rtgi::RawWriter w(output.add(out));
        w.buf() = *sceneText;
        w.close();
    }
    output.commit(a.fsync);
    progress.finish();
    return kOk;
}

// The axis of --up and --from-up, as 'y' or 'z' (either case accepted).
CLI::Option* addAxisOption(CLI::App& app, const std::string& name, char& axis, const std::string& help) {
    return app
        .add_option_function<std::string>(
            name, [&axis](const std::string& v) { axis = char(std::tolower(static_cast<unsigned char>(v[0]))); }, help)
        ->check(CLI::IsMember({"y", "z"}, CLI::ignore_case))
        ->type_name("y|z");
}

// Fills `a` from the command line; std::nullopt when there is work to do, else the exit
// code (0 after --help, 2 after a bad command line, its message printed).
std::optional<int> parseArgs(int argc, char** argv, Args& a) {
    CLI::App app{kDescription, "rtgi-convert"};
    rtgi::cli::setUp(app);
    app.footer(kFooter);
    std::vector<std::string> files;
    bool info = false;
    app.add_option("FILES", files, "IN OUT to convert, or FILE with --info")->take_all()->type_name("");
    app.add_flag("--info", info,
                 "print format, meshes, triangles, vertices, materials, frames,\n"
                 "animations and bounds of the model FILE");
    app.add_flag("--json", a.json, "with --info: print one JSON object instead of text");

    const char* conversion = "conversion options";
    auto* frame = app.add_option("--frame", a.frame,
                                 "MD2: write keyframe N (decoded on the CPU); with --animation,\n"
                                 "the animation's N-th frame")
                      ->check(CLI::Range(0L, 1000000000L))
                      ->type_name("N")
                      ->group(conversion);
    app.add_flag("--all-frames", a.allFrames,
                 "MD2: write every frame as OUT_000.EXT, OUT_001.EXT, ... (OBJs\n"
                 "share one OUT.mtl)")
        ->excludes(frame)
        ->group(conversion);
    app.add_option("--animation", a.animation,
                   "MD2: the frames of animation NAME only (as a sequence unless\n"
                   "--frame); an unknown name lists the model's animations")
        ->check(CLI::Validator([](std::string& v) { return v.empty() ? "needs a name" : ""; }, "", "name"))
        ->type_name("NAME")
        ->group(conversion);
    app.add_option("--scale", a.scale, "multiply positions by S (S > 0)")
        ->check(rtgi::cli::number([](double v) { return v > 0 && std::isfinite(float(v)); }, "positive"))
        ->type_name("S")
        ->group(conversion);
    addAxisOption(app, "--up", a.up, "make Y or Z the up axis (a rotation about X, never a mirror)")->group(conversion);
    addAxisOption(app, "--from-up", a.fromUp,
                  "the input's up axis (default: z for 3DS, MD2 and STL, y else);\n"
                  "with --up, or with a JSON target")
        ->group(conversion);
    app.add_flag("--recompute-normals", a.recomputeNormals, "smooth angle-weighted normals over faces sharing a position")
        ->group(conversion);
    app.add_option("--weld", a.weld,
                   "merge vertices equal within EPS (position, normal, UV);\n"
                   "0 merges exact duplicates")
        ->check(rtgi::cli::nonNegative())
        ->type_name("EPS")
        ->group(conversion);
    app.add_flag("--merge-meshes", a.mergeMeshes, "one mesh per material")->group(conversion);
    app.add_flag("--drop-degenerate", a.dropDegenerate, "remove triangles with a repeated corner or zero area")
        ->group(conversion);
    app.add_flag("--copy-textures", a.copyTextures,
                 "copy found textures beside OUT and name them there (OBJ);\n"
                 "otherwise they are referenced relative to OUT's folder")
        ->group(conversion);
    app.add_flag("--ascii", a.ascii, "text PLY and STL (default binary; OFF is always text)")->group(conversion);
    app.add_flag("--strict", a.strict,
                 "fail (exit 1, nothing written) when OUT's format cannot hold\n"
                 "something of the model; otherwise a warning lists what is dropped")
        ->group(conversion);
    app.add_flag("--force", a.force, "replace existing output files")->group(conversion);
    app.add_flag("--fsync", a.fsync,
                 "flush outputs to disk before renaming them into place (also\n"
                 "safe against a power cut; slower)")
        ->group(conversion);
    app.add_flag("-q,--quiet", a.quiet,
                 "no progress bar and no warnings (the progress bar shows only\n"
                 "on a terminal, after a second)")
        ->group(conversion);

    // What needs IN, OUT and the options together.
    auto check = [&] {
        using rtgi::cli::usageError;
        if (info) {
            if (files.size() != 1) usageError("--info takes one file");
            a.mode = Args::Mode::Info;
            a.input = files[0];
            return;
        }
        if (files.empty()) usageError("nothing to do");
        if (files.size() != 2) usageError("expected IN OUT (or --info FILE)");
        a.mode = Args::Mode::Convert;
        a.input = files[0];
        a.output = files[1];
        const auto target = rtgi::outputTargetFor(a.output);
        if (!target)
            usageError("cannot write '" + a.output + "': output must be " + rtgi::writtenLabels(", ") + " or JSON, by extension");
        if (a.json) usageError("--json goes with --info");
        const bool scene = target->scene;
        if (a.fromUp && !a.up && !scene) usageError("--from-up needs --up");
        if (scene && (a.allFrames || (!a.animation.empty() && a.frame < 0)))
            usageError("a scene JSON holds one frame: give --frame N (with --animation, its N-th frame)");
    };
    return rtgi::cli::parse(app, argc, argv, check);
}

} // namespace

int main(int argc, char** argv) {
    Args a;
    if (auto exit = parseArgs(argc, argv, a)) return *exit;
    gQuiet = a.quiet;
    rtgi::ScopedLogSink sink(quietLog);
    try {
        return a.mode == Args::Mode::Info ? runInfo(a) : runConvert(a);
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
