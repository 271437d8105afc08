// Every model assimp and glmark2 ship in our formats loads; every file in assimp's
// invalid/ loads or fails with a clear error; random and mutated bytes never crash.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "TestData.h"
#include "Writers.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/ModelFactory.h"

using namespace rtgi;
namespace fs = std::filesystem;

namespace {
// Loads or throws rtgi::Error with a message naming the file; anything else fails.
void loadOrClearError(const fs::path& p) {
    try {
        C3DModel m = loadModel(p);
        (void)m;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos) << e.what();
    }
}
std::vector<fs::path> filesIn(const std::string& dir, std::initializer_list<const char*> exts) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (auto& e : fs::directory_iterator(dir, ec)) {
        std::string x = e.path().extension().string();
        for (auto& c : x) c = char(std::tolower(static_cast<unsigned char>(c)));
        for (const char* want : exts) if (x == want) out.push_back(e.path());
    }
    return out;
}
} // namespace

TEST(Robustness, AssimpInvalidFolder) {
    const std::string dir = "/usr/share/assimp/models/invalid";
    if (!fs::exists(dir)) RTGI_SKIP_MISSING() << "assimp-testmodels not installed (" << dir << ")";
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    int n = 0;
    for (auto& e : fs::directory_iterator(dir)) { loadOrClearError(e.path()); ++n; }
    EXPECT_GT(n, 10);
    // The two OBJ ones specifically: out-of-range indices are an error with a line.
    try {
        loadModel(dir + "/malformed.obj");
        ADD_FAILURE() << "malformed.obj loaded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("line 23"), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadModel(dir + "/empty.3ds"), Error);
}

// Packaged models of our formats that load without a triangle, and why; every other one
// must load with triangles. None of them is invalid: a model that starts failing to load
// fails this test.
const std::pair<const char*, const char*> kNoTriangles[] = {
    {"point_cloud.obj", "only p statements: points, which the renderer does not draw"},
    {"testpoints.obj", "only p statements"},
    {"testline.obj", "only l statements: lines, which the renderer does not draw"},
};

TEST(Robustness, AssimpModelsOfOurFormats) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    int n = 0;
    for (const char* d : {"/usr/share/assimp/models/3DS", "/usr/share/assimp/models/OBJ", "/usr/share/assimp/models/MD2",
                          "/usr/share/glmark2/models"})
        for (auto& p : filesIn(d, {".3ds", ".obj", ".md2"})) {
            SCOPED_TRACE(p.string());
            ++n;
            bool noTriangles = false;
            for (const auto& [name, why] : kNoTriangles) noTriangles |= p.filename() == name;
            try {
                C3DModel m = loadModel(p);  // validates what it returns
                if (noTriangles) {
                    EXPECT_EQ(m.triangleCount(), 0u);
                } else {
                    EXPECT_GT(m.triangleCount(), 0u);
                    EXPECT_GT(m.vertices.size(), 0u);
                }
            } catch (const Error& e) {
                ADD_FAILURE() << "a valid model failed to load: " << e.what();
            }
        }
    if (n == 0) RTGI_SKIP_MISSING() << "assimp-testmodels and glmark2-data not installed";
}

TEST(Robustness, RandomAndMutatedBytes) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    std::mt19937 rng(1234);
    std::vector<test::Bytes> seeds = {test::make3ds(), test::makeMd2(),
                                      test::bytesOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\nf -1 -2 -3 1\n")};
    const char* names[] = {"m.3ds", "m.md2", "m.obj"};
    for (int round = 0; round < 3000; ++round) {
        std::size_t s = std::size_t(round % 3);
        test::Bytes b = seeds[s];
        int flips = 1 + int(rng() % 4);
        for (int k = 0; k < flips; ++k) b[rng() % b.size()] = std::byte(rng() & 0xFF);
        try {
            C3DModel m = loadModelFromMemory(b, names[s]);
        } catch (const Error&) {
        }
    }
    for (int round = 0; round < 300; ++round) {
        test::Bytes b(rng() % 256);
        for (auto& x : b) x = std::byte(rng() & 0xFF);
        if (b.size() >= 2 && round % 2) { b[0] = std::byte{0x4D}; b[1] = std::byte{0x4D}; }
        try {
            C3DModel m = loadModelFromMemory(b, "r.obj");
        } catch (const Error&) {
        }
    }
}
