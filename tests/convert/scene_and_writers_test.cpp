// rtgi-convert's scene JSON (parsed back with the demo's own SceneFile parser) and our
// PLY/OFF/STL writers (read back with OpenMesh's readers directly, and compared with what
// OpenMesh's own writers produce from the same model).
#include <gtest/gtest.h>

#include <unistd.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include "TestData.h"
#include "Writers.h"
#include "core/Log.h"
#include "model/ModelFactory.h"
#include "model/export/ModelExport.h"
#include "model/export/SceneWriter.h"
#include "scene/SceneFile.h"

namespace {

namespace fs = std::filesystem;
using rtgi::C3DModel;

fs::path freshDir(const std::string& name) {
    auto d = rtgi::test::outputDir("convert-scene") / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string slurp(const fs::path& p) {
    std::ifstream f(p, std::ios::binary);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
}

std::string shellQuote(const std::string& s) {
    std::string o = "'";
    for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return o + "'";
}

struct Run {
    int rc = -1;
    std::string err;
};
// rtgi-convert with `args`, stdout and stderr captured.
Run run(const std::vector<std::string>& args) {
    // ctest runs each test in its own process, several at once: the pid keeps their
    // capture files apart (a per-process counter alone collided).
    static int n = 0;
    const fs::path errFile = rtgi::test::outputDir("convert-scene") /
                             ("stderr-" + std::to_string(::getpid()) + "-" + std::to_string(n++) + ".txt");
    std::string cmd = shellQuote(rtgi::test::convertPath());
    for (const auto& a : args) cmd += " " + shellQuote(a);
    cmd += " > " + shellQuote(errFile.string()) + " 2>&1";
    Run r;
    const int st = std::system(cmd.c_str());
    r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    r.err = slurp(errFile);
    fs::remove(errFile);
    return r;
}

C3DModel load(const fs::path& p) {
    rtgi::ScopedLogSink quiet([](rtgi::LogLevel, std::string_view) {});
    return rtgi::loadModel(p);
}

bool hasTemporaries(const fs::path& dir) {
    for (auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp-") != std::string::npos) return true;
    return false;
}

// 3DS (Z-up) to the demo's Y-up world, as changeUpAxis(Z, Y) maps it.
glm::vec3 zUpToY(const glm::vec3& p) { return {p.x, p.z, -p.y}; }

void expectVec(const glm::vec3& a, const glm::vec3& b, const char* what) {
    EXPECT_EQ(a.x, b.x) << what;
    EXPECT_EQ(a.y, b.y) << what;
    EXPECT_EQ(a.z, b.z) << what;
}

// make3ds's quad, plus: a second camera (with roll), and two coloured lights.
rtgi::test::Bytes make3dsWithLights() {
    using namespace rtgi::test;
    Bytes verts; put16(verts, 4);
    float v[4][3] = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 3}};
    for (auto& p : v) for (float c : p) putF(verts, c);
    Bytes faces; put16(faces, 2);
    for (Tri3ds t : {Tri3ds{0, 1, 2}, Tri3ds{0, 2, 3}}) { put16(faces, t.a); put16(faces, t.b); put16(faces, t.c); put16(faces, 7); }
    Bytes tri = chunk(0x4110, verts);
    putRaw(tri, chunk(0x4120, faces));
    Bytes obj; putStr(obj, "quad"); putRaw(obj, chunk(0x4100, tri));
    Bytes editor = chunk(0x4000, obj);
    auto camera = [&](const char* name, std::initializer_list<float> f) {
        Bytes cam; for (float x : f) putF(cam, x);
        Bytes o; putStr(o, name); putRaw(o, chunk(0x4700, cam));
        putRaw(editor, chunk(0x4000, o));
    };
    camera("front", {1.5f, -10.25f, 2.0f, 1.0f, 0.5f, 1.0f, 0.0f, 50.0f});  // eye, target, roll, lens
    camera("tilted", {0.0f, 0.0f, 9.0f, 0.0f, 0.0f, 0.0f, 15.0f, 28.0f});
    auto light = [&](const char* name, glm::vec3 pos, glm::vec3 rgb) {
        Bytes l; for (int k = 0; k < 3; ++k) putF(l, pos[k]);
        Bytes c; for (int k = 0; k < 3; ++k) putF(c, rgb[k]);
        putRaw(l, chunk(0x0010, c));
        Bytes o; putStr(o, name); putRaw(o, chunk(0x4600, l));
        putRaw(editor, chunk(0x4000, o));
    };
    light("lamp", {1.0f, 2.0f, 3.0f}, {1.0f, 0.5f, 0.25f});
    light("fill", {-4.0f, 0.1f, 7.5f}, {0.2f, 0.3f, 0.4f});
    Bytes ver; put32(ver, 3);
    Bytes main = chunk(0x0002, ver);
    putRaw(main, chunk(0x3D3D, editor));
    return chunk(0x4D4D, main);
}

} // namespace

TEST(ConvertScene, Sibenik3dsToSceneJsonLoadsInTheDemosParser) {
    RTGI_REQUIRE_SCENE(in, "sibenik-3ds/sibenik.3DS");
    auto dir = freshDir("sibenik");
    const fs::path json = dir / "sibenik.json";
    // --strict: a scene holds the camera (and would hold lights), so nothing is refused.
    auto r = run({in.string(), json.string(), "--strict", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    EXPECT_FALSE(hasTemporaries(dir));
    const C3DModel src = load(in);
    ASSERT_EQ(src.cameras.size(), 1u);

    const rtgi::SceneDescription d = rtgi::parseSceneFile(json);
    ASSERT_EQ(d.models.size(), 1u);
    EXPECT_EQ(d.models[0].name, "sibenik");
    EXPECT_EQ(fs::weakly_canonical(d.models[0].path), fs::weakly_canonical(dir / "sibenik.obj"));
    // Y-up already: no rotation in the entry.
    EXPECT_EQ(d.models[0].transform.rotate, glm::quat(1, 0, 0, 0));
    const C3DModel obj = load(d.models[0].path);
    EXPECT_EQ(obj.triangleCount(), 80479u);
    EXPECT_EQ(obj.materials.size(), 18u);
    // The OBJ is the 3DS rotated to Y-up: its bounds are the 3DS bounds mapped.
    const auto bs = src.bounds(), bo = obj.bounds();
    expectVec(bo.min, glm::vec3(bs.min.x, bs.min.z, -bs.max.y), "bounds min");
    expectVec(bo.max, glm::vec3(bs.max.x, bs.max.z, -bs.min.y), "bounds max");
    // The start pose is the 3DS camera, in the same frame, exactly.
    ASSERT_TRUE(d.camera.eye && d.camera.target);
    expectVec(*d.camera.eye, zUpToY(src.cameras[0].position), "eye");
    expectVec(*d.camera.target, zUpToY(src.cameras[0].target), "target");
    EXPECT_FLOAT_EQ(d.camera.fovDegrees, rtgi::verticalFovFromLens(src.cameras[0].lensMm));
    EXPECT_NEAR(d.camera.fovDegrees, 2.0 * std::atan(12.0 / src.cameras[0].lensMm) * 180.0 / M_PI, 1e-4);
    EXPECT_TRUE(d.camera.path.empty());
    EXPECT_TRUE(d.lights.empty());  // Sibenik has none: the demo adds its own

    // The same target as OBJ still refuses under --strict: OBJ cannot hold the camera.
    r = run({in.string(), (dir / "plain.obj").string(), "--strict", "--quiet"});
    EXPECT_EQ(r.rc, 1);
    EXPECT_NE(r.err.find("1 camera"), std::string::npos) << r.err;
}

TEST(ConvertScene, CamerasAndLightsBecomeTheScenesStartPoseAndPointLights) {
    auto dir = freshDir("lights");
    const fs::path in = dir / "room.3ds";
    {
        auto b = make3dsWithLights();
        std::ofstream f(in, std::ios::binary);
        f.write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
    }
    const C3DModel src = load(in);
    ASSERT_EQ(src.cameras.size(), 2u);
    ASSERT_EQ(src.lights.size(), 2u);

    auto r = run({in.string(), (dir / "room.json").string()});
    ASSERT_EQ(r.rc, 0) << r.err;
    // The first camera is the start pose; the second (and its roll) is dropped, named.
    EXPECT_NE(r.err.find("1 camera (tilted; the scene holds one start pose)"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("2 lights"), std::string::npos) << "lights are kept: " << r.err;
    const auto d = rtgi::parseSceneFile(dir / "room.json");
    ASSERT_EQ(d.models.size(), 1u);
    EXPECT_TRUE(fs::exists(dir / "room.obj") && fs::exists(dir / "room.mtl"));
    EXPECT_EQ(load(d.models[0].path).triangleCount(), 2u);
    ASSERT_TRUE(d.camera.eye);
    expectVec(*d.camera.eye, zUpToY(src.cameras[0].position), "eye");
    expectVec(*d.camera.target, zUpToY(src.cameras[0].target), "target");
    EXPECT_FLOAT_EQ(d.camera.fovDegrees, rtgi::verticalFovFromLens(50.0f));
    EXPECT_NEAR(d.camera.fovDegrees, 26.9915f, 1e-3f);  // 50 mm on a 24 mm frame height
    ASSERT_EQ(d.lights.size(), 2u);
    const auto b = src.bounds();
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_EQ(d.lights[i].name, src.lights[i].name);
        expectVec(d.lights[i].colour, src.lights[i].color, "colour");
        expectVec(d.lights[i].position, zUpToY(src.lights[i].position), "light position");
        EXPECT_FLOAT_EQ(d.lights[i].range, glm::length(b.max - b.min));
        EXPECT_EQ(d.lights[i].intensity, 1.0f);
        EXPECT_FALSE(d.lights[i].circle);
    }
    EXPECT_EQ(d.lights[0].colour, glm::vec3(1.0f, 0.5f, 0.25f));

    // --strict refuses the second camera (and writes nothing); with one camera it passes.
    r = run({in.string(), (dir / "strict.json").string(), "--strict"});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("tilted"), std::string::npos) << r.err;
    for (const char* f : {"strict.json", "strict.obj", "strict.mtl"}) EXPECT_FALSE(fs::exists(dir / f)) << f;

    // --up z keeps the OBJ Z-up; the entry rotates it into the world, and camera and lights
    // are world positions either way.
    r = run({in.string(), (dir / "zup.json").string(), "--up", "z", "--quiet"});
    ASSERT_EQ(r.rc, 0) << r.err;
    const auto z = rtgi::parseSceneFile(dir / "zup.json");
    const glm::quat expected(glm::radians(glm::vec3(-90.0f, 0.0f, 0.0f)));
    EXPECT_NEAR(glm::dot(z.models[0].transform.rotate, expected), 1.0f, 1e-6f);
    expectVec(*z.camera.eye, *d.camera.eye, "eye with --up z");
    expectVec(z.lights[1].position, d.lights[1].position, "light with --up z");
    const C3DModel zObj = load(z.models[0].path), yObj = load(d.models[0].path);
    ASSERT_EQ(zObj.vertices.size(), yObj.vertices.size());
    for (std::size_t i = 0; i < zObj.vertices.size(); ++i) {
        const glm::vec3 w = z.models[0].transform.rotate * zObj.vertices[i].position;
        EXPECT_LT(glm::length(w - yObj.vertices[i].position), 1e-5f) << i;
    }

    // Refusals: an OBJ in the way, and sequences (a scene holds one frame).
    std::ofstream(dir / "taken.obj") << "mine\n";
    r = run({in.string(), (dir / "taken.json").string()});
    EXPECT_EQ(r.rc, 1) << r.err;
    EXPECT_NE(r.err.find("taken.obj"), std::string::npos) << r.err;
    EXPECT_EQ(slurp(dir / "taken.obj"), "mine\n");
    EXPECT_FALSE(fs::exists(dir / "taken.json"));
    EXPECT_EQ(run({in.string(), (dir / "seq.json").string(), "--all-frames"}).rc, 2);
    EXPECT_FALSE(hasTemporaries(dir));
}

// ---------------------------------------------------------------------------------------
// Our PLY/OFF/STL writers against OpenMesh's readers.

namespace {

using TriMesh = OpenMesh::TriMesh_ArrayKernelT<>;

struct ReadBack {
    bool ok = false;
    std::size_t vertices = 0, faces = 0;
    rtgi::Bounds bounds;
    bool normals = false, texcoords = false;
    TriMesh mesh;
};

ReadBack readWithOpenMesh(const fs::path& p) {
    ReadBack r;
    r.mesh.request_vertex_normals();
    r.mesh.request_vertex_texcoords2D();
    OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal | OpenMesh::IO::Options::VertexTexCoord;
    omerr().disable();  // "Face has equal vertices" and friends: counted below instead
    r.ok = OpenMesh::IO::read_mesh(r.mesh, p.string(), opt, true);
    omerr().enable();
    r.vertices = r.mesh.n_vertices();
    r.faces = r.mesh.n_faces();
    for (auto vh : r.mesh.vertices()) {
        const auto& q = r.mesh.point(vh);
        r.bounds.add({q[0], q[1], q[2]});
    }
    r.normals = opt.check(OpenMesh::IO::Options::VertexNormal);
    r.texcoords = opt.check(OpenMesh::IO::Options::VertexTexCoord);
    return r;
}

// A model with what a writer can get wrong: several meshes, texture coordinates, a
// triangle with a repeated corner, a non-manifold edge (three faces on one edge), and
// coordinates whose shortest text is long.
C3DModel trickyModel(bool withUv) {
    C3DModel m;
    m.format = rtgi::ModelFormat::Obj;
    m.sourceName = "tricky";
    const int n = 7;
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            rtgi::Vertex v;
            v.position = {float(x) * 0.1f + 1e-7f, float(y) / 3.0f, -123456.789f + float(x * y)};
            v.normal = glm::normalize(glm::vec3(float(x) - 3.0f, 1.0f, float(y) * 0.5f));
            v.uv = withUv ? glm::vec2(float(x) / 6.0f, 1.0f - float(y) / 7.0f) : glm::vec2(0.0f);
            m.vertices.push_back(v);
        }
    rtgi::Mesh a, b;
    a.name = "a";
    b.name = "b";
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const std::uint32_t i = std::uint32_t(y * n + x);
            auto& mesh = y < 3 ? a : b;
            for (std::uint32_t k : {i, i + 1, i + n + 1, i, i + n + 1, i + n}) mesh.indices.push_back(k);
        }
    b.indices.insert(b.indices.end(), {5, 5, 6});    // repeated corner
    b.indices.insert(b.indices.end(), {0, 1, 20});   // third face on edge 0-1... (0,1 used by the grid's first quad)
    b.indices.insert(b.indices.end(), {1, 0, 30});   // and a fourth, reversed
    m.meshes = {a, b};
    m.validate();
    return m;
}

void compareWithOpenMesh(const C3DModel& m, const fs::path& dir, const std::string& tag) {
    struct Case { rtgi::ModelFormat f; bool binary; const char* ext; };
    const Case cases[] = {{rtgi::ModelFormat::Ply, true, ".ply"}, {rtgi::ModelFormat::Ply, false, ".ply"},
                          {rtgi::ModelFormat::Off, false, ".off"}, {rtgi::ModelFormat::Stl, true, ".stl"},
                          {rtgi::ModelFormat::Stl, false, ".stl"}};
    bool anyUv = false;
    for (const auto& v : m.vertices) anyUv |= v.uv != glm::vec2(0.0f);
    const auto mb = m.bounds();
    for (const Case& c : cases) {
        const std::string name = tag + (c.binary ? "-bin" : "-text");
        const fs::path ours = dir / (name + "-ours" + c.ext), theirs = dir / (name + "-openmesh" + c.ext);
        rtgi::writeMeshFile(m, c.f, c.binary, ours);
        rtgi::writeOpenMesh(m, c.f, c.binary, theirs);
        const std::string what = ours.filename().string();
        ReadBack a = readWithOpenMesh(ours), b = readWithOpenMesh(theirs);
        ASSERT_TRUE(a.ok) << what;
        ASSERT_TRUE(b.ok) << what;
        // Same counts as from OpenMesh's own file; the model's bounds exactly (OpenMesh's
        // own text PLY and OFF keep 6 significant digits: -123456.789 comes back as
        // -123457, so its bounds only match to that).
        EXPECT_EQ(a.faces, b.faces) << what;
        EXPECT_EQ(a.vertices, b.vertices) << what;
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.bounds.min[k], mb.min[k]) << what << " axis " << k;
            EXPECT_EQ(a.bounds.max[k], mb.max[k]) << what << " axis " << k;
            const float tol = c.binary ? 0.0f : 1e-5f * std::fmax(std::fabs(mb.min[k]), std::fabs(mb.max[k]));
            EXPECT_NEAR(b.bounds.min[k], mb.min[k], tol) << what << " axis " << k;
            EXPECT_NEAR(b.bounds.max[k], mb.max[k], tol) << what << " axis " << k;
        }
        if (c.f == rtgi::ModelFormat::Stl) {
            // STL has no indices: OpenMesh welds corners by position and drops the
            // zero-area triangle (two corners at one point).
            EXPECT_EQ(a.faces, m.triangleCount() - 1) << what;
            continue;
        }
        // Indexed formats keep every triangle (the repeated corner went to copies).
        EXPECT_EQ(a.faces, m.triangleCount()) << what;
        ASSERT_TRUE(a.normals) << what;
        EXPECT_EQ(a.texcoords, anyUv) << what;
        // The model's vertices come first, bit-identical, in order.
        ASSERT_GE(a.vertices, m.vertices.size()) << what;
        std::size_t bad = 0;
        for (std::size_t i = 0; i < m.vertices.size(); ++i) {
            const auto vh = a.mesh.vertex_handle(int(i));
            const auto& p = a.mesh.point(vh);
            const auto& nn = a.mesh.normal(vh);
            const rtgi::Vertex& v = m.vertices[i];
            bool same = p[0] == v.position.x && p[1] == v.position.y && p[2] == v.position.z &&
                        nn[0] == v.normal.x && nn[1] == v.normal.y && nn[2] == v.normal.z;
            if (anyUv) same = same && a.mesh.texcoord2D(vh)[0] == v.uv.x && a.mesh.texcoord2D(vh)[1] == v.uv.y;
            bad += same ? 0 : 1;
        }
        EXPECT_EQ(bad, 0u) << what;
        // Every triangle of the model, as OpenMesh read it (positions; corner order up to
        // a rotation, since a face's first halfedge is OpenMesh's choice).
        std::size_t t = 0, wrong = 0;
        for (const auto& me : m.meshes)
            for (std::size_t k = 0; k + 2 < me.indices.size(); k += 3, ++t) {
                const auto fh = a.mesh.face_handle(int(t));
                std::vector<glm::vec3> got;
                for (auto vh : a.mesh.fv_range(fh)) got.push_back({a.mesh.point(vh)[0], a.mesh.point(vh)[1], a.mesh.point(vh)[2]});
                bool match = false;
                for (int rot = 0; rot < 3 && got.size() == 3; ++rot) {
                    bool all = true;
                    for (int j = 0; j < 3; ++j) all = all && got[std::size_t((j + rot) % 3)] == m.vertices[me.indices[k + std::size_t(j)]].position;
                    match = match || all;
                }
                wrong += match ? 0 : 1;
            }
        EXPECT_EQ(wrong, 0u) << what;
    }
}

} // namespace

TEST(ConvertWriters, OutputsComeFromTheFormatRegistry) {
    using rtgi::ModelFormat;
    EXPECT_EQ(rtgi::outputTargetFor("a/b.PLY"), rtgi::OutputTarget{.format = ModelFormat::Ply});
    EXPECT_EQ(rtgi::outputTargetFor("b.om"), rtgi::OutputTarget{.format = ModelFormat::Om});
    EXPECT_EQ(rtgi::outputTargetFor("scene.Json"), (rtgi::OutputTarget{.format = ModelFormat::Obj, .scene = true}));
    EXPECT_FALSE(rtgi::outputTargetFor("read-only.3ds"));   // 3DS and MD2 are read, not written
    EXPECT_FALSE(rtgi::outputTargetFor("frames.md2"));
    EXPECT_FALSE(rtgi::outputTargetFor("unknown.xyz"));
    EXPECT_EQ(rtgi::writtenLabels(), "OBJ, OFF, PLY, STL, OM");
    EXPECT_EQ(rtgi::toString(*rtgi::outputTargetFor("s.json")), "json");
    EXPECT_EQ(rtgi::toString(*rtgi::outputTargetFor("s.stl")), "stl");
    // What a target drops follows its row's holds: PLY keeps normals but no materials,
    // STL neither; OBJ keeps both.
    C3DModel m;
    m.vertices.resize(3);
    m.meshes.push_back({.name = "m", .material = 0, .indices = {0, 1, 2}});
    m.materials.push_back({.name = "brick"});
    auto has = [](const std::vector<std::string>& lines, const std::string& what) {
        for (const auto& l : lines)
            if (l.find(what) != std::string::npos) return true;
        return false;
    };
    const auto ply = rtgi::droppedBy(m, {.format = ModelFormat::Ply});
    EXPECT_TRUE(has(ply, "1 material (brick)"));
    EXPECT_FALSE(has(ply, "vertex normals"));
    EXPECT_TRUE(has(rtgi::droppedBy(m, {.format = ModelFormat::Stl}), "vertex normals (STL keeps one normal per face)"));
    EXPECT_TRUE(rtgi::droppedBy(m, {.format = ModelFormat::Obj}).empty());
}

TEST(ConvertWriters, OpenMeshReadsOurPlyOffStlLikeItsOwn) {
    auto dir = freshDir("writers");
    compareWithOpenMesh(trickyModel(true), dir, "uv");
    compareWithOpenMesh(trickyModel(false), dir, "nouv");
    // The header says what the body holds.
    rtgi::writeMeshFile(trickyModel(false), rtgi::ModelFormat::Ply, true, dir / "h.ply");
    const std::string h = slurp(dir / "h.ply");
    EXPECT_EQ(h.find("property float s"), std::string::npos);
    EXPECT_NE(h.find("format binary_little_endian 1.0"), std::string::npos);
    EXPECT_NE(h.find("property list uchar int vertex_indices"), std::string::npos);
    rtgi::writeMeshFile(trickyModel(true), rtgi::ModelFormat::Stl, true, dir / "h.stl");
    const std::string stl = slurp(dir / "h.stl");
    EXPECT_NE(stl.compare(0, 5, "solid"), 0) << "a binary STL must not start like a text one";
    EXPECT_EQ(stl.size(), 84u + 50u * trickyModel(true).triangleCount());
}

TEST(ConvertWriters, SponzaThroughOurWritersReadsBackInOpenMesh) {
    RTGI_REQUIRE_SCENE(in, "sponza/sponza.obj");
    const C3DModel m = load(in);
    auto dir = freshDir("sponza-writers");
    for (auto [f, binary, ext] : {std::tuple{rtgi::ModelFormat::Ply, true, ".ply"}, std::tuple{rtgi::ModelFormat::Off, false, ".off"},
                                  std::tuple{rtgi::ModelFormat::Stl, true, ".stl"}}) {
        const fs::path ours = dir / (std::string("ours") + ext), theirs = dir / (std::string("openmesh") + ext);
        rtgi::writeMeshFile(m, f, binary, ours);
        rtgi::writeOpenMesh(m, f, binary, theirs);
        ReadBack a = readWithOpenMesh(ours), b = readWithOpenMesh(theirs);
        ASSERT_TRUE(a.ok && b.ok) << ext;
        EXPECT_EQ(a.faces, b.faces) << ext;
        if (f != rtgi::ModelFormat::Stl) {
            EXPECT_EQ(a.faces, m.triangleCount()) << ext;
        }
        // Ours exactly the model's; OpenMesh's (text OFF: 6 digits) to its precision.
        const auto mb = m.bounds();
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(a.bounds.min[k], mb.min[k]) << ext;
            EXPECT_EQ(a.bounds.max[k], mb.max[k]) << ext;
            EXPECT_NEAR(b.bounds.min[k], mb.min[k], 1e-5f * std::fabs(mb.min[k])) << ext;
            EXPECT_NEAR(b.bounds.max[k], mb.max[k], 1e-5f * std::fabs(mb.max[k])) << ext;
        }
    }
}
