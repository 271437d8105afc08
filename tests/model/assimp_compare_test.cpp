// Our triangle counts against assimp's, file by file: aiProcess_Triangulate, counting
// only triangle faces (what aiProcess_SortByPType would keep). Where assimp fails and we
// load, or the other way round, the test says so and a table below documents why.
#include <gtest/gtest.h>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <filesystem>
#include <map>

#include "TestData.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/ModelFactory.h"

using namespace rtgi;
namespace fs = std::filesystem;

namespace {

std::optional<std::size_t> assimpTriangles(const fs::path& p) {
    Assimp::Importer imp;
    const aiScene* s = imp.ReadFile(p.string(), aiProcess_Triangulate | aiProcess_SortByPType);
    if (!s) return std::nullopt;
    std::size_t n = 0;
    for (unsigned m = 0; m < s->mNumMeshes; ++m)
        for (unsigned f = 0; f < s->mMeshes[m]->mNumFaces; ++f) n += s->mMeshes[m]->mFaces[f].mNumIndices == 3;
    return n;
}

// Files where we differ from assimp on purpose (file name -> reason).
const std::map<std::string, std::string> kKnownDifferences = {
    {"box_UTF16BE.obj", "assimp 5.2 reads the UTF-16 BE text as garbage and finds 0 triangles; we decode it: 12"},
    {"empty.obj", "zero bytes: assimp fails, we fail too (\"empty file\")"},
    {"malformed.obj", "out-of-range and zero indices: assimp fails, and so do we (error naming line 23)"},
};

void compare(const fs::path& p) {
    auto theirs = assimpTriangles(p);
    std::optional<std::size_t> ours;
    std::string err;
    try {
        ours = loadModel(p).triangleCount();
    } catch (const Error& e) {
        err = e.what();
    }
    auto known = kKnownDifferences.find(p.filename().string());
    if (ours && theirs) {
        if (known == kKnownDifferences.end()) {
            EXPECT_EQ(*ours, *theirs) << p;
        }
        std::printf("  %-40s ours %6zu  assimp %6zu\n", p.filename().string().c_str(), *ours, *theirs);
    } else {
        std::printf("  %-40s ours %s  assimp %s\n", p.filename().string().c_str(),
                    ours ? std::to_string(*ours).c_str() : ("error: " + err).c_str(),
                    theirs ? std::to_string(*theirs).c_str() : "failed");
        if (theirs && !ours && known == kKnownDifferences.end()) ADD_FAILURE() << p << ": we fail where assimp loads: " << err;
    }
}

std::vector<fs::path> modelFiles() {
    std::vector<fs::path> out;
    for (const char* d : {"/usr/share/assimp/models/3DS", "/usr/share/assimp/models/OBJ", "/usr/share/assimp/models/MD2",
                          "/usr/share/assimp/models/invalid", "/usr/share/glmark2/models"}) {
        std::error_code ec;
        for (auto& e : fs::directory_iterator(d, ec)) {
            std::string x = e.path().extension().string();
            for (auto& c : x) c = char(std::tolower(static_cast<unsigned char>(c)));
            if (x == ".3ds" || x == ".obj" || x == ".md2") out.push_back(e.path());
        }
    }
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

TEST(AssimpCompare, SystemModels) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    auto files = modelFiles();
    if (files.empty()) RTGI_SKIP_MISSING() << "assimp-testmodels and glmark2-data not installed";
    for (auto& f : files) compare(f);
}

TEST(AssimpCompare, Scenes) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    std::string absent;
    for (const char* s : {"sponza/sponza.obj", "sibenik/sibenik.obj", "sibenik-3ds/sibenik.3DS",
                          "cornell-box/CornellBox-Original.obj", "cornell-box/CornellBox-Sphere.obj",
                          "cornell-box/water.obj"}) {
        if (auto p = test::sceneFile(s)) compare(*p);
        else absent += std::string(" ") + s;
    }
    if (!absent.empty()) RTGI_SKIP_MISSING() << "scene data absent under " << test::scenesDir() << ":" << absent;
}
