// rtgi-convert as a user runs it: round trips, every output format read back, bad input,
// refusals, and what a killed conversion leaves behind.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "TestData.h"
#include "Writers.h"
#include "core/Log.h"
#include "model/CMd2Model.h"
#include "model/ModelFactory.h"
#include "model/export/AtomicOutput.h"
#include "model/export/ModelExport.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using rtgi::C3DModel;

struct Run {
    int rc = -1;
    std::string err;  // stderr (and stdout)
};

// Spawns rtgi-convert with `args`; extra environment entries appended to ours.
pid_t spawnTool(const std::vector<std::string>& args, const fs::path& errFile, const std::vector<std::string>& env = {}) {
    std::vector<std::string> argv{rtgi::test::convertPath()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> cargv;
    for (auto& a : argv) cargv.push_back(a.data());
    cargv.push_back(nullptr);
    std::vector<std::string> envs;
    for (char** e = environ; *e; ++e) envs.emplace_back(*e);
    envs.insert(envs.end(), env.begin(), env.end());
    std::vector<char*> cenv;
    for (auto& e : envs) cenv.push_back(e.data());
    cenv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    pid_t pid = -1;
    if (posix_spawn(&pid, cargv[0], &fa, nullptr, cargv.data(), cenv.data()) != 0) pid = -1;
    posix_spawn_file_actions_destroy(&fa);
    return pid;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

Run run(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
    static int n = 0;
    const fs::path errFile = rtgi::test::outputDir("convert-tool") / ("stderr-" + std::to_string(::getpid()) + "-" +
                                                                      std::to_string(n++) + ".txt");
    Run r;
    pid_t pid = spawnTool(args, errFile, env);
    if (pid < 0) return r;
    int st = 0;
    waitpid(pid, &st, 0);
    r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.err = slurp(errFile);
    fs::remove(errFile);
    return r;
}

void writeFile(const fs::path& p, const std::string& s) {
    std::ofstream f(p, std::ios::binary);
    f << s;
}
void writeBytes(const fs::path& p, const rtgi::test::Bytes& b) {
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

// A fresh, empty folder for one test.
fs::path freshDir(const std::string& name) {
    auto d = rtgi::test::outputDir("convert-tool") / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// Files in `dir` whose names mark them as our temporaries.
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> out;
    for (auto& e : fs::directory_iterator(dir)) {
        const std::string n = e.path().filename().string();
        if (n.find(".tmp-") != std::string::npos) out.push_back(n);
    }
    return out;
}

C3DModel load(const fs::path& p) {
    rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    return rtgi::loadModel(p);
}

void expectSameBounds(const C3DModel& a, const C3DModel& b) {
    auto ba = a.bounds(), bb = b.bounds();
    for (int k = 0; k < 3; ++k) {
        const float tol = 1e-6f * std::fmax(1.0f, std::fabs(ba.min[k]) + std::fabs(ba.max[k]));
        EXPECT_NEAR(ba.min[k], bb.min[k], tol) << "axis " << k;
        EXPECT_NEAR(ba.max[k], bb.max[k], tol) << "axis " << k;
    }
}

std::vector<std::string> materialNames(const C3DModel& m) {
    std::vector<std::string> n;
    for (const auto& x : m.materials) n.push_back(x.name);
    return n;
}

} // namespace

TEST(ConvertTool, HelpDocumentsEveryOption) {
    auto h = run({"--help"});
    EXPECT_EQ(h.rc, 0);
    for (const char* o : {"--info", "--json", "--frame", "--all-frames", "--animation", "--scale", "--up", "--from-up",
                          "--recompute-normals", "--weld", "--merge-meshes", "--drop-degenerate", "--copy-textures",
                          "--ascii", "--strict", "--force", "--fsync", "--quiet", "--help", "exit codes"})
        EXPECT_NE(h.err.find(o), std::string::npos) << o;
    EXPECT_EQ(run({}).rc, 2);
    EXPECT_EQ(run({"a.obj"}).rc, 2);
    EXPECT_EQ(run({"a.obj", "b.xyz"}).rc, 2);
    EXPECT_EQ(run({"a.obj", "b.obj", "--scale", "-1"}).rc, 2);
    EXPECT_EQ(run({"a.obj", "b.obj", "--up", "x"}).rc, 2);
    EXPECT_EQ(run({"a.obj", "b.obj", "--frame"}).rc, 2);
    EXPECT_EQ(run({"a.obj", "b.obj", "--bogus"}).rc, 2);
}

TEST(ConvertTool, OptionsComeInAnyOrder) {
    auto dir = freshDir("any-order");
    writeFile(dir / "t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string in = (dir / "t.obj").string();
    for (auto args : std::vector<std::vector<std::string>>{
             {"--info", "--json", in}, {"--json", "--info", in}, {in, "--json", "--info"}, {"--info", in, "--json"}}) {
        auto r = run(args);
        EXPECT_EQ(r.rc, 0) << args[0] << " " << args[1] << " " << args[2] << ": " << r.err;
        const auto json = r.err.find('{');
        ASSERT_NE(json, std::string::npos) << r.err;
        EXPECT_EQ(nlohmann::json::parse(r.err.substr(json), nullptr, false).value("triangles", -1), 1) << r.err;
    }
    // Conversion options before, between and after IN and OUT.
    auto r = run({"--scale", "2", in, "--up", "z", (dir / "out.ply").string(), "--ascii"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(slurp(dir / "out.ply").find("format ascii"), std::string::npos);
    EXPECT_NEAR(load(dir / "out.ply").bounds().max[2], 2.0f, 1e-6f);   // scaled, and Y turned into Z
}

TEST(ConvertTool, UsageErrorsNameTheOptionAndWhatItAccepts) {
    auto unknown = run({"--info", "--bogus", "a.obj"});
    EXPECT_EQ(unknown.rc, 2);
    EXPECT_NE(unknown.err.find("--bogus"), std::string::npos) << unknown.err;
    auto axis = run({"a.obj", "b.obj", "--up", "x"});
    EXPECT_EQ(axis.rc, 2);
    EXPECT_NE(axis.err.find("--up"), std::string::npos) << axis.err;
    EXPECT_NE(axis.err.find("{y,z}"), std::string::npos) << axis.err;
    auto both = run({"a.md2", "b.obj", "--all-frames", "--frame", "2"});
    EXPECT_EQ(both.rc, 2);
    EXPECT_NE(both.err.find("--frame"), std::string::npos) << both.err;
    EXPECT_NE(both.err.find("--all-frames"), std::string::npos) << both.err;
    // A usage error is reported before any file is touched.
    auto json = run({"a.obj", "b.obj", "--json"});
    EXPECT_EQ(json.rc, 2);
    EXPECT_NE(json.err.find("--json goes with --info"), std::string::npos) << json.err;
}

TEST(ConvertTool, Sibenik3dsToObjKeepsTrianglesBoundsAndMaterials) {
    RTGI_REQUIRE_SCENE(in, "sibenik-3ds/sibenik.3DS");
    auto dir = freshDir("sibenik");
    auto r = run({in.string(), (dir / "sibenik.obj").string(), "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    C3DModel a = load(in), b = load(dir / "sibenik.obj");
    EXPECT_EQ(b.triangleCount(), 80479u);
    EXPECT_EQ(b.materials.size(), 18u);
    EXPECT_EQ(a.triangleCount(), b.triangleCount());
    EXPECT_EQ(materialNames(a), materialNames(b));
    expectSameBounds(a, b);
    EXPECT_TRUE(temporaries(dir).empty());
}

TEST(ConvertTool, SponzaObjToPlyKeepsTrianglesAndBounds) {
    RTGI_REQUIRE_SCENE(in, "sponza/sponza.obj");
    auto dir = freshDir("sponza");
    auto r = run({in.string(), (dir / "sponza.ply").string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.err.find("20 materials"), std::string::npos) << r.err;  // the warning says what PLY drops
    C3DModel a = load(in), b = load(dir / "sponza.ply");
    EXPECT_EQ(a.triangleCount(), b.triangleCount());
    expectSameBounds(a, b);
    // Binary PLY by default.
    EXPECT_NE(slurp(dir / "sponza.ply").find("format binary_little_endian"), std::string::npos);
}

TEST(ConvertTool, Md2FrameTenEqualsCpuInterpolation) {
    auto in = rtgi::test::systemFile("/usr/share/assimp/models/MD2/sydney.md2");
    if (!in) RTGI_SKIP_MISSING() << "assimp-testmodels not installed";
    auto dir = freshDir("md2frame");
    auto r = run({in->string(), (dir / "f10.obj").string(), "--frame", "10", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    C3DModel src = load(*in), out = load(dir / "f10.obj");
    ASSERT_TRUE(src.keyframes);
    std::vector<glm::vec3> p, n;
    rtgi::interpolateMd2(*src.keyframes, 10, 10, 0.0f, p, n);
    ASSERT_EQ(src.meshes.size(), out.meshes.size());
    float scale = 0.0f;
    for (auto& q : p) scale = std::fmax(scale, glm::length(q));
    for (std::size_t mi = 0; mi < src.meshes.size(); ++mi) {
        const auto& si = src.meshes[mi].indices;
        const auto& oi = out.meshes[mi].indices;
        ASSERT_EQ(si.size(), oi.size());
        std::size_t bad = 0;
        for (std::size_t c = 0; c < si.size(); ++c)
            if (glm::length(out.vertices[oi[c]].position - p[si[c]]) > 1e-5f * scale) ++bad;
        EXPECT_EQ(bad, 0u);
    }
    // Not frame 0: the frames differ.
    rtgi::interpolateMd2(*src.keyframes, 0, 0, 0.0f, p, n);
    bool differs = false;
    for (std::size_t c = 0; c < src.meshes[0].indices.size() && !differs; ++c)
        differs = out.vertices[out.meshes[0].indices[c]].position != p[src.meshes[0].indices[c]];
    EXPECT_TRUE(differs);
}

TEST(ConvertTool, Md2SequencesAndAnimations) {
    auto dir = freshDir("md2seq");
    rtgi::test::Md2Spec spec;
    spec.numFrames = 5;  // stand1 stand2 run1 run2 run3
    writeBytes(dir / "m.md2", rtgi::test::makeMd2(spec));
    auto r = run({(dir / "m.md2").string(), (dir / "all.obj").string(), "--all-frames", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    for (int i = 0; i < 5; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "all_%03d.obj", i);
        ASSERT_TRUE(fs::exists(dir / name)) << name;
        EXPECT_NE(slurp(dir / name).find("mtllib all.mtl"), std::string::npos);
        EXPECT_EQ(load(dir / name).triangleCount(), 1u);
    }
    EXPECT_TRUE(fs::exists(dir / "all.mtl"));
    EXPECT_FALSE(fs::exists(dir / "all_005.obj"));
    r = run({(dir / "m.md2").string(), (dir / "run.obj").string(), "--animation", "run", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_TRUE(fs::exists(dir / "run_002.obj"));
    EXPECT_FALSE(fs::exists(dir / "run_003.obj"));
    // run_000 is frame 2: vertex v at (v + 2, v, 0).
    EXPECT_FLOAT_EQ(load(dir / "run_000.obj").bounds().min.x, 2.0f);
    r = run({(dir / "m.md2").string(), (dir / "x.obj").string(), "--animation", "walk"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("stand, run"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "x_000.obj"));
    r = run({(dir / "m.md2").string(), (dir / "y.obj").string(), "--frame", "5"});
    EXPECT_EQ(r.rc, 1) << r.err;
    // Without a frame choice: frame 0, and a warning that the others were dropped.
    r = run({(dir / "m.md2").string(), (dir / "z.obj").string()});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.err.find("4 animation frames"), std::string::npos) << r.err;
    EXPECT_TRUE(temporaries(dir).empty());
}

TEST(ConvertTool, EveryOutputFormatReadsBack) {
    auto dir = freshDir("formats");
    writeBytes(dir / "q.3ds", rtgi::test::make3ds(2.0f));
    const C3DModel src = load(dir / "q.3ds");
    for (const char* ext : {".obj", ".ply", ".off", ".stl", ".om"})
        for (bool ascii : {false, true}) {
            const fs::path out = dir / (std::string(ascii ? "a" : "b") + ext);
            std::vector<std::string> args{(dir / "q.3ds").string(), out.string(), "--quiet"};
            if (ascii) args.push_back("--ascii");
            auto r = run(args);
            ASSERT_EQ(r.rc, 0) << ext << ": " << r.err;
            C3DModel back = load(out);
            EXPECT_EQ(back.triangleCount(), src.triangleCount()) << ext;
            expectSameBounds(src, back);
            if (std::string(ext) == ".obj") {
                EXPECT_EQ(materialNames(back), materialNames(src));
                const auto mtl = slurp(dir / (std::string(ascii ? "a" : "b") + ".mtl"));
                EXPECT_NE(mtl.find("map_Kd tex.png"), std::string::npos) << mtl;
                EXPECT_NE(mtl.find("Kd 1 0 0"), std::string::npos) << mtl;
                // Texture coordinates survive.
                EXPECT_EQ(back.vertices[back.meshes[0].indices[2]].uv, glm::vec2(0, 1));
            }
        }
    // OpenMesh formats in, too: PLY -> OBJ.
    auto r = run({(dir / "b.ply").string(), (dir / "fromply.obj").string(), "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(load(dir / "fromply.obj").triangleCount(), 2u);
    EXPECT_TRUE(temporaries(dir).empty());
}

TEST(ConvertTool, TransformsAndCleanUps) {
    auto dir = freshDir("transforms");
    // Y-up OBJ: a triangle at height y = 1..3, two meshes of one material, a duplicate
    // vertex and a degenerate triangle.
    writeFile(dir / "t.mtl", "newmtl m\nKd 1 1 1\n");
    writeFile(dir / "t.obj", "mtllib t.mtl\nv 0 1 0\nv 1 1 0\nv 0 3 0\nv 0 3 0\n"
                             "o a\nusemtl m\nf 1 2 3\no b\nusemtl m\nf 1 2 4\nf 1 1 2\n");
    auto r = run({(dir / "t.obj").string(), (dir / "z.obj").string(), "--up", "z", "--scale", "2", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    auto b = load(dir / "z.obj").bounds();
    EXPECT_FLOAT_EQ(b.min.z, 2.0f);  // y became z, doubled
    EXPECT_FLOAT_EQ(b.max.z, 6.0f);
    EXPECT_FLOAT_EQ(b.max.y, 0.0f);
    r = run({(dir / "t.obj").string(), (dir / "c.obj").string(), "--merge-meshes", "--drop-degenerate", "--weld", "0",
             "--recompute-normals", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    auto c = load(dir / "c.obj");
    EXPECT_EQ(c.meshes.size(), 1u);
    EXPECT_EQ(c.triangleCount(), 2u);
    for (const auto& v : c.vertices) EXPECT_NEAR(std::fabs(v.normal.z), 1.0f, 1e-6f);
}

TEST(ConvertTool, BadInputExitsOneAndWritesNothing) {
    auto dir = freshDir("bad");
    rtgi::test::Bytes full = rtgi::test::make3ds();
    writeBytes(dir / "trunc.3ds", rtgi::test::Bytes(full.begin(), full.begin() + std::ptrdiff_t(full.size() / 2)));
    auto md2 = rtgi::test::makeMd2();
    writeBytes(dir / "trunc.md2", rtgi::test::Bytes(md2.begin(), md2.begin() + 100));
    writeFile(dir / "garbage.obj", "v 0 0 0\nf 1 2 3\n");
    const char garbage3ds[] = "MM\xff\xff\xff\xff garbage";   // a main chunk claiming 4 GiB
    writeFile(dir / "garbage.3ds", std::string(garbage3ds, sizeof garbage3ds - 1));
    writeFile(dir / "garbage.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999\nend_header\n");
    writeFile(dir / "garbage.stl", std::string(84, '\x7f'));
    writeFile(dir / "empty.off", "");
    std::vector<fs::path> inputs;
    for (auto& e : fs::directory_iterator(dir)) inputs.push_back(e.path());
    const std::string invalid = "/usr/share/assimp/models/invalid";
    if (fs::exists(invalid))
        for (auto& e : fs::directory_iterator(invalid)) inputs.push_back(e.path());
    inputs.push_back(dir / "absent.obj");
    const fs::path outDir = dir / "out";
    fs::create_directories(outDir);
    std::size_t bad = 0;
    for (const auto& in : inputs) {
        // The loader tests accept some of assimp's "invalid" files (malformed2.obj is a
        // cube with one empty face line): those convert. Everything the loaders reject,
        // and every model without triangles, must fail.
        bool loads = false;
        try {
            loads = load(in).triangleCount() > 0;
        } catch (const rtgi::Error&) {
        }
        if (loads) {
            auto r = run({in.string(), (outDir / "ok.obj").string(), "--quiet"});
            EXPECT_EQ(r.rc, 0) << in << ": " << r.err;
            fs::remove_all(outDir);
            fs::create_directories(outDir);
            continue;
        }
        ++bad;
        for (const char* ext : {".obj", ".ply"}) {
            const fs::path out = outDir / (std::string("o") + ext);
            auto r = run({in.string(), out.string(), "--quiet"});
            EXPECT_EQ(r.rc, 1) << in << " -> " << ext << ": " << r.err;
            EXPECT_NE(r.err.find(in.string()), std::string::npos) << "message names the file: " << r.err;
            EXPECT_FALSE(fs::exists(out)) << in;
            EXPECT_TRUE(fs::is_empty(outDir)) << in << ": output folder not empty";
        }
    }
    EXPECT_GE(bad, fs::exists(invalid) ? 20u : 7u);
    // The allocation bomb is refused from its header, quickly.
    if (fs::exists(invalid + "/OutOfMemory.off")) {
        auto r = run({invalid + "/OutOfMemory.off", (outDir / "o.obj").string()});
        EXPECT_NE(r.err.find("cannot fit"), std::string::npos) << r.err;
    } else {
        RTGI_SKIP_MISSING() << "assimp-testmodels not installed (" << invalid << "): only the generated inputs ran";
    }
    auto r = run({(dir / "garbage.obj").string(), (outDir / "o.obj").string()});
    EXPECT_NE(r.err.find("garbage.obj: line 2"), std::string::npos) << r.err;
}

TEST(ConvertTool, RefusesExistingOutputAndTheInput) {
    auto dir = freshDir("refuse");
    writeFile(dir / "t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    writeFile(dir / "old.obj", "old contents\n");
    auto r = run({(dir / "t.obj").string(), (dir / "old.obj").string()});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "old.obj"), "old contents\n");
    EXPECT_FALSE(fs::exists(dir / "old.mtl"));
    // An existing MTL is protected too.
    writeFile(dir / "new.mtl", "mine\n");
    EXPECT_EQ(run({(dir / "t.obj").string(), (dir / "new.obj").string()}).rc, 1);
    EXPECT_EQ(slurp(dir / "new.mtl"), "mine\n");
    EXPECT_FALSE(fs::exists(dir / "new.obj"));
    // The input, by another name, even with --force.
    const std::string original = slurp(dir / "t.obj");
    fs::create_directories(dir / "sub");
    const std::string alias = (dir / "sub" / ".." / "t.obj").string();
    r = run({(dir / "t.obj").string(), alias, "--force"});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "t.obj"), original);
    fs::create_symlink(dir / "t.obj", dir / "link.obj");
    EXPECT_EQ(run({(dir / "t.obj").string(), (dir / "link.obj").string(), "--force"}).rc, 1);
    EXPECT_EQ(slurp(dir / "t.obj"), original);
    // --force replaces.
    r = run({(dir / "t.obj").string(), (dir / "old.obj").string(), "--force", "--quiet"});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_EQ(load(dir / "old.obj").triangleCount(), 1u);
    EXPECT_TRUE(temporaries(dir).empty());
}

TEST(ConvertTool, StrictRefusesWhatTheFormatCannotHold) {
    auto dir = freshDir("strict");
    writeBytes(dir / "q.3ds", rtgi::test::make3ds());
    auto r = run({(dir / "q.3ds").string(), (dir / "q.stl").string(), "--strict"});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("1 material (red)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("texture coordinates"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "q.stl"));
    EXPECT_TRUE(temporaries(dir).empty());
    // Without --strict: written, with the same list as a warning.
    r = run({(dir / "q.3ds").string(), (dir / "q.stl").string()});
    EXPECT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 material (red)"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("1 camera"), std::string::npos) << r.err;
    EXPECT_TRUE(fs::exists(dir / "q.stl"));
}

TEST(ConvertTool, CopyTexturesAndRelativeReferences) {
    auto dir = freshDir("textures");
    fs::create_directories(dir / "in");
    fs::create_directories(dir / "out");
    writeBytes(dir / "in" / "q.3ds", rtgi::test::make3ds());
    writeFile(dir / "in" / "tex.png", "not really a png");
    auto r = run({(dir / "in" / "q.3ds").string(), (dir / "out" / "rel.obj").string(), "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(slurp(dir / "out" / "rel.mtl").find("map_Kd ../in/tex.png"), std::string::npos);
    r = run({(dir / "in" / "q.3ds").string(), (dir / "out" / "cp.obj").string(), "--copy-textures", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_NE(slurp(dir / "out" / "cp.mtl").find("map_Kd tex.png"), std::string::npos);
    EXPECT_EQ(slurp(dir / "out" / "tex.png"), "not really a png");
    auto back = load(dir / "out" / "cp.obj");
    ASSERT_EQ(back.textures.size(), 1u);
    EXPECT_TRUE(back.textures[0].found());
}

// A large OBJ: n x n grid of quads.
static void writeGrid(const fs::path& p, int n) {
    std::ofstream f(p);
    for (int y = 0; y <= n; ++y)
        for (int x = 0; x <= n; ++x) f << "v " << x * 0.001 << ' ' << y * 0.001 << " 0.123456789\n";
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            int a = y * (n + 1) + x + 1;
            f << "f " << a << ' ' << a + 1 << ' ' << a + n + 2 << ' ' << a + n + 1 << '\n';
        }
}

// Kills rtgi-convert while it writes (RTGI_CONVERT_SLOW_WRITE pauses between 16 KiB
// chunks) and checks what is left. SIGKILL cannot be caught: the old output stays intact,
// and the temporary `.big.tmp-PID.obj` stays behind, recognisable by name.
static void killMidWrite(int sig) {
    auto dir = freshDir(sig == SIGKILL ? "kill9" : "term");
    writeGrid(dir / "in.obj", 300);
    auto r = run({(dir / "in.obj").string(), (dir / "big.obj").string(), "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const std::string old = slurp(dir / "big.obj"), oldMtl = slurp(dir / "big.mtl");
    ASSERT_GT(old.size(), 1000000u);
    const fs::path errFile = dir / "stderr.txt";
    pid_t pid = spawnTool({(dir / "in.obj").string(), (dir / "big.obj").string(), "--force", "--quiet", "--scale", "2"},
                          errFile, {"RTGI_CONVERT_SLOW_WRITE=1"});
    ASSERT_GT(pid, 0);
    // The temporary's name as AtomicOutput.h documents it, spelled out here: a tool that
    // wrote elsewhere (into big.obj itself) must not pass for one that did not start.
    const fs::path tmp = dir / (".big.tmp-" + std::to_string(pid) + ".obj");
    // Wait until the new OBJ is part-written (the MTL is written first, in one chunk), or
    // until the old output changes under its final name, which fails below.
    const auto start = std::chrono::steady_clock::now();
    std::error_code ec;
    while (!(fs::exists(tmp, ec) && fs::file_size(tmp, ec) > 100000) && fs::file_size(dir / "big.obj", ec) == old.size() &&
           std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const bool started = fs::exists(tmp, ec);
    ::kill(pid, sig);
    int st = 0;
    waitpid(pid, &st, 0);
    ASSERT_TRUE(WIFSIGNALED(st)) << "the tool finished before the kill landed";
    EXPECT_EQ(WTERMSIG(st), sig);
    EXPECT_TRUE(slurp(dir / "big.obj") == old) << "old output changed";
    ASSERT_TRUE(started) << "the writer never wrote its temporary: " << slurp(errFile);
    EXPECT_TRUE(slurp(dir / "big.mtl") == oldMtl) << "old MTL changed";
    auto left = temporaries(dir);
    if (sig == SIGKILL) {
        EXPECT_TRUE(fs::exists(tmp)) << "expected the killed writer's temporary";
        for (auto& n : left) EXPECT_NE(n.find(".tmp-" + std::to_string(pid)), std::string::npos) << n;
        for (auto& n : left) fs::remove(dir / n);
    } else {
        EXPECT_TRUE(left.empty()) << "a caught signal removes the temporaries: " << left.size() << " left";
    }
}

TEST(ConvertTool, SigkillDuringWriteLeavesOldOutputIntact) { killMidWrite(SIGKILL); }
TEST(ConvertTool, SigtermDuringWriteRemovesTemporaries) { killMidWrite(SIGTERM); }
