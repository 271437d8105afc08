// rtgi-convert: inspect and convert models.
//
//     rtgi-convert --info scenes/sponza/sponza.obj [--json]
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
constexpr int kOk = 0, kBadInput = 1, kUsage = 2;

// The format lists come from the format registry (model/ModelFormat.h).
const std::string kHelp = std::string(
    "usage: rtgi-convert --info FILE [--json]\n"
    "       rtgi-convert IN OUT [options]\n"
    "\n"
    "Reads ") + rtgi::formatLabels() + " (OBJ with its MTL).\n"
    "Writes " + rtgi::writtenLabels() + ", chosen by OUT's extension (OBJ with an MTL of the\n"
    "same name), or JSON: an rtgi-demo scene file with the geometry beside it as\n"
    "OUT.obj + OUT.mtl, the first camera as the start pose (vertical fov from the lens\n"
    "on a 36x24 mm frame) and the lights as point lights; the model is made Y-up (the\n"
    "demo's up) unless --up z.\n"
    "\n"
    "  --info FILE         print format, meshes, triangles, vertices, materials, frames,\n"
    "                      animations and bounds of a model\n"
    "  --json              with --info: print one JSON object instead of text\n"
    "\n"
    "conversion options:\n"
    "  --frame N           MD2: write keyframe N (decoded on the CPU); with --animation,\n"
    "                      the animation's N-th frame\n"
    "  --all-frames        MD2: write every frame as OUT_000.EXT, OUT_001.EXT, ... (OBJs\n"
    "                      share one OUT.mtl)\n"
    "  --animation NAME    MD2: the frames of animation NAME only (as a sequence unless\n"
    "                      --frame); an unknown name lists the model's animations\n"
    "  --scale S           multiply positions by S (S > 0)\n"
    "  --up y|z            make Y or Z the up axis (a rotation about X, never a mirror)\n"
    "  --from-up y|z       the input's up axis (default: z for 3DS, MD2 and STL, y else);\n"
    "                      with --up, or with a JSON target\n"
    "  --recompute-normals smooth angle-weighted normals over faces sharing a position\n"
    "  --weld EPS          merge vertices equal within EPS (position, normal, UV);\n"
    "                      0 merges exact duplicates\n"
    "  --merge-meshes      one mesh per material\n"
    "  --drop-degenerate   remove triangles with a repeated corner or zero area\n"
    "  --copy-textures     copy found textures beside OUT and name them there (OBJ);\n"
    "                      otherwise they are referenced relative to OUT's folder\n"
    "  --ascii             text PLY and STL (default binary; OFF is always text)\n"
    "  --strict            fail (exit 1, nothing written) when OUT's format cannot hold\n"
    "                      something of the model; otherwise a warning lists what is dropped\n"
    "  --force             replace existing output files\n"
    "  --fsync             flush outputs to disk before renaming them into place (also\n"
    "                      safe against a power cut; slower)\n"
    "  --quiet             no progress bar and no warnings (the progress bar shows only\n"
    "                      on a terminal, after a second)\n"
    "  --help              this text\n"
    "\n"
    "The input is never overwritten. An interrupted run leaves existing outputs intact;\n"
    "after SIGKILL, temporaries named .OUT.tmp-PID.EXT may remain beside OUT.\n"
    "\n"
    "exit codes: 0 ok, 1 bad input or refused, 2 usage\n";

struct Args {
    enum class Mode { None, Info, Convert, Help } mode = Mode::None;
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

int usage(const std::string& why) {
    std::fprintf(stderr, "rtgi-convert: %s\n%s", why.c_str(), kHelp.c_str());
    return kUsage;
}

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

bool parseNumber(const char* s, double& v) {
    char* end = nullptr;
    errno = 0;
    v = std::strtod(s, &end);
    return end != s && *end == '\0' && errno == 0 && std::isfinite(v);
}

} // namespace

int main(int argc, char** argv) {
    Args a;
    std::vector<std::string> positional;
    bool help = false;
    for (int i = 1; i < argc; ++i) {
        std::string s = argv[i];
        auto value = [&](const char* what) -> const char* {
            if (i + 1 >= argc) return nullptr;
            (void)what;
            return argv[++i];
        };
        double num = 0;
        if (s == "--help" || s == "-h") help = true;
        else if (s == "--json") a.json = true;
        else if (s == "--info") {
            const char* v = value("file");
            if (!v) return usage("--info needs a file");
            if (a.mode == Args::Mode::Info) return usage("--info given twice");
            a.mode = Args::Mode::Info;
            a.input = v;
        } else if (s == "--frame") {
            const char* v = value("N");
            if (!v || !parseNumber(v, num) || num < 0 || num != std::floor(num) || num > 1e9)
                return usage("--frame needs a frame number >= 0");
            a.frame = long(num);
        } else if (s == "--all-frames") a.allFrames = true;
        else if (s == "--animation") {
            const char* v = value("NAME");
            if (!v || !*v) return usage("--animation needs a name");
            a.animation = v;
        } else if (s == "--scale") {
            const char* v = value("S");
            if (!v || !parseNumber(v, num) || !(num > 0) || !std::isfinite(float(num)))
                return usage("--scale needs a positive number");
            a.scale = float(num);
        } else if (s == "--up" || s == "--from-up") {
            const char* v = value("axis");
            std::string ax = v ? v : "";
            if (ax != "y" && ax != "z" && ax != "Y" && ax != "Z") return usage(s + " needs y or z");
            (s == "--up" ? a.up : a.fromUp) = char(std::tolower(static_cast<unsigned char>(ax[0])));
        } else if (s == "--weld") {
            const char* v = value("EPS");
            if (!v || !parseNumber(v, num) || num < 0) return usage("--weld needs a tolerance >= 0");
            a.weld = float(num);
        } else if (s == "--recompute-normals") a.recomputeNormals = true;
        else if (s == "--merge-meshes") a.mergeMeshes = true;
        else if (s == "--drop-degenerate") a.dropDegenerate = true;
        else if (s == "--copy-textures") a.copyTextures = true;
        else if (s == "--ascii") a.ascii = true;
        else if (s == "--strict") a.strict = true;
        else if (s == "--force") a.force = true;
        else if (s == "--fsync") a.fsync = true;
        else if (s == "--quiet" || s == "-q") a.quiet = true;
        else if (s.size() > 1 && s[0] == '-') return usage("unknown argument '" + s + "'");
        else positional.push_back(s);
    }
    if (help) {
        std::fputs(kHelp.c_str(), stdout);
        return kOk;
    }
    if (a.mode == Args::Mode::Info) {
        if (!positional.empty()) return usage("--info takes one file");
    } else if (positional.size() == 2) {
        a.mode = Args::Mode::Convert;
        a.input = positional[0];
        a.output = positional[1];
        if (!rtgi::outputTargetFor(a.output))
            return usage("cannot write '" + a.output + "': output must be " + rtgi::writtenLabels(", ") + " or JSON, by extension");
        if (a.json) return usage("--json goes with --info");
        if (a.allFrames && a.frame >= 0) return usage("--frame and --all-frames exclude each other");
        const bool scene = rtgi::outputTargetFor(a.output)->scene;
        if (a.fromUp && !a.up && !scene) return usage("--from-up needs --up");
        if (scene && (a.allFrames || (!a.animation.empty() && a.frame < 0)))
            return usage("a scene JSON holds one frame: give --frame N (with --animation, its N-th frame)");
    } else if (positional.empty()) {
        return usage("nothing to do");
    } else {
        return usage("expected IN OUT (or --info FILE)");
    }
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
