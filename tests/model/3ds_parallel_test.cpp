// The 3DS loader builds its meshes on several threads (core/ParallelFor.h); the model,
// the warnings and the errors must be exactly those of the serial build, RTGI_THREADS=1.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "../common/TestData.h"
#include "SameModel.h"
#include "Writers.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/C3dsModel.h"
#include "model/ModelFactory.h"

using namespace rtgi;
using namespace rtgi::test;

namespace {

// What one load gives: the model or the error message, and every warning in order.
struct Outcome {
    std::optional<C3DModel> model;
    std::string error;
    std::vector<std::string> log;
};

template <class Load>
Outcome outcome(const char* threads, Load&& load) {
    ScopedThreads t(threads);
    Outcome o;
    ScopedLogSink capture([&](LogLevel, std::string_view m) { o.log.emplace_back(m); });
    try {
        o.model = load();
    } catch (const Error& e) {
        o.error = e.what();
    }
    return o;
}

template <class Load>
void expectSameAtAnyThreadCount(Load&& load) {
    const Outcome serial = outcome("1", load);
    for (const char* threads : {"2", "3", "8"}) {
        SCOPED_TRACE(std::string("RTGI_THREADS=") + threads);
        const Outcome parallel = outcome(threads, load);
        EXPECT_EQ(parallel.error, serial.error);
        EXPECT_EQ(parallel.log, serial.log);
        ASSERT_EQ(parallel.model.has_value(), serial.model.has_value());
        if (serial.model) expectSameModel(*parallel.model, *serial.model);
    }
}

// One object of a synthetic 3DS file: a wavy grid of side x side vertices whose faces
// have mixed smoothing masks (so stars mix groups, and some faces are flat), the first
// half of the faces in `material`, the rest in `second` (none when empty).
struct GridSpec {
    std::string name;
    int side = 8;
    std::string material = "stone";
    std::string second;
    int badFace = -1;  // this face's first index points past the vertex list
};

Bytes gridObject(const GridSpec& g) {
    const int n = g.side;
    Bytes verts;
    put16(verts, std::uint16_t(n * n));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            putF(verts, float(x));
            putF(verts, float(y));
            putF(verts, std::sin(0.7f * float(x)) * std::cos(0.4f * float(y)));
        }
    const int faces = 2 * (n - 1) * (n - 1);
    Bytes f;
    put16(f, std::uint16_t(faces));
    for (int y = 0; y + 1 < n; ++y)
        for (int x = 0; x + 1 < n; ++x) {
            const std::uint16_t v = std::uint16_t(y * n + x), r = std::uint16_t(v + 1),
                                u = std::uint16_t(v + n), ur = std::uint16_t(v + n + 1);
            const int face = 2 * (y * (n - 1) + x);
            put16(f, face == g.badFace ? std::uint16_t(n * n + 3) : v); put16(f, r); put16(f, ur); put16(f, 0);
            put16(f, v); put16(f, ur); put16(f, u); put16(f, 0);
        }
    auto group = [&](const std::string& name, int from, int to) {
        Bytes b;
        putStr(b, name);
        put16(b, std::uint16_t(to - from));
        for (int i = from; i < to; ++i) put16(b, std::uint16_t(i));
        putRaw(f, chunk(0x4130, b));
    };
    if (g.second.empty()) {
        group(g.material, 0, faces);
    } else {
        group(g.material, 0, faces / 2);
        group(g.second, faces / 2, faces);
    }
    Bytes sm;
    for (int i = 0; i < faces; ++i) put32(sm, i % 7 == 0 ? 0u : (1u << (i % 3)) | (i % 5 == 0 ? 8u : 0u));
    putRaw(f, chunk(0x4150, sm));
    Bytes tri = chunk(0x4110, verts);
    putRaw(tri, chunk(0x4120, f));
    Bytes obj;
    putStr(obj, g.name);
    putRaw(obj, chunk(0x4100, tri));
    return chunk(0x4000, obj);
}

Bytes gridFile(const std::vector<GridSpec>& objects) {
    Bytes name;
    putStr(name, "stone");
    Bytes editor = chunk(0xAFFF, chunk(0xA000, name));
    for (const GridSpec& g : objects) putRaw(editor, gridObject(g));
    return chunk(0x4D4D, chunk(0x3D3D, editor));
}

// More meshes than threads, of uneven sizes (the biggest is built first), several with
// undefined materials, whose warnings must come in mesh order.
std::vector<GridSpec> manyGrids() {
    std::vector<GridSpec> g;
    for (int i = 0; i < 13; ++i) {
        GridSpec s;
        s.name = "grid" + std::to_string(i);
        s.side = 3 + (i * 7) % 40;
        if (i % 4 == 1) s.material = "ghost" + std::to_string(i);
        if (i % 3 == 2) s.second = i % 2 ? "stone" : "phantom" + std::to_string(i);
        g.push_back(s);
    }
    return g;
}

} // namespace

TEST(ThreeDsParallel, SyntheticMeshesMatchSerial) {
    const Bytes file = gridFile(manyGrids());
    const Outcome serial = outcome("1", [&] { return C3DModel(C3dsModel(file, "grids.3ds")); });
    ASSERT_TRUE(serial.model) << serial.error;
    EXPECT_GT(serial.model->meshes.size(), 13u);  // the two-material grids split
    EXPECT_FALSE(serial.log.empty());             // the ghosts and phantoms warn
    expectSameAtAnyThreadCount([&] { return C3DModel(C3dsModel(file, "grids.3ds")); });
}

TEST(ThreeDsParallel, ErrorsAreTheSerialOnes) {
    // Bad faces in two meshes: the error is the first one's (its offset), and the
    // warnings of the meshes before it are logged, as the serial build does.
    std::vector<GridSpec> g = manyGrids();
    g[5].badFace = 4;
    g[9].badFace = 0;
    const Bytes file = gridFile(g);
    const Outcome serial = outcome("1", [&] { return C3DModel(C3dsModel(file, "bad.3ds")); });
    ASSERT_FALSE(serial.model);
    EXPECT_NE(serial.error.find("face index"), std::string::npos) << serial.error;
    // grid1 and grid2 warn; grid5 fails before its own material is looked up.
    ASSERT_EQ(serial.log.size(), 2u);
    EXPECT_NE(serial.log[0].find("'grid1' uses undefined material 'ghost1'"), std::string::npos) << serial.log[0];
    EXPECT_NE(serial.log[1].find("'grid2' uses undefined material 'phantom2'"), std::string::npos) << serial.log[1];
    expectSameAtAnyThreadCount([&] { return C3DModel(C3dsModel(file, "bad.3ds")); });
}

TEST(ThreeDsParallel, SibenikMatchesSerial) {
    RTGI_REQUIRE_SCENE(path, "sibenik-3ds/sibenik.3DS");
    expectSameAtAnyThreadCount([&] { return loadModel(path); });
}

TEST(ThreeDsParallel, PackagedModelsMatchSerial) {
    std::vector<std::filesystem::path> files;
    for (const char* dir : {"/usr/share/assimp/models/3DS", "/usr/share/glmark2/models"}) {
        std::error_code ec;
        for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
            std::string x = e.path().extension().string();
            for (char& c : x) c = char(std::tolower(static_cast<unsigned char>(c)));
            if (x == ".3ds") files.push_back(e.path());
        }
    }
    if (files.empty())
        RTGI_SKIP_MISSING() << "no packaged 3DS models (assimp-testmodels, glmark2-data) in "
                        "/usr/share/assimp/models/3DS or /usr/share/glmark2/models";
    for (const auto& f : files) {
        SCOPED_TRACE(f.string());
        expectSameAtAnyThreadCount([&] { return loadModel(f); });
    }
}
