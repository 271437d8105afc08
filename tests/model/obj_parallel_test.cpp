// The OBJ loader's parallel parse (model/detail/ObjChunks.h) against its serial parse:
// the same model, bit for bit, and the same error, for real scenes and for synthetic
// files whose chunk boundaries fall everywhere (LoadOptions::objChunkBytes).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>

#include "TestData.h"
#include "SameModel.h"
#include "Writers.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/CObjModel.h"
#include "model/ModelFactory.h"
#include "model/detail/ObjChunks.h"

using namespace rtgi;
using rtgi::test::bytesOf;
using rtgi::test::expectSameModel;
using rtgi::test::ScopedThreads;

namespace {

// Whether the chunked parse takes the text on (true) or gives up (false); the load itself
// cannot tell, because a give-up falls back to the serial parse, which must be tested too.
bool chunkedTakes(std::string_view text, std::size_t chunkBytes) {
    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<std::uint32_t> cv, ct, cn, triSlot, triGroup;
    std::vector<detail::ObjSlot> slots;
    std::vector<std::string> mtllibs;
    bool missing = false;
    detail::ObjArrays a{pos, nrm, uv, cv, ct, cn, triSlot, triGroup, slots, mtllibs, missing};
    return detail::parseObjChunked(text, "test.obj", {}, chunkBytes, a);
}

const char* kLibA = "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\nmap_Kd green.png\n";
const char* kLibB = "newmtl blue\nKd 0 0 1\nmap_Kd blue.png\nnewmtl red\nKd 0.5 0 0\n";

LoadOptions withLibraries(std::size_t chunkBytes = 0) {
    LoadOptions o;
    o.objChunkBytes = chunkBytes;
    o.readFile = [](const std::string& name) -> std::optional<std::vector<std::byte>> {
        if (name == "a.mtl") return bytesOf(kLibA);
        if (name == "b.mtl") return bytesOf(kLibB);
        return std::nullopt;
    };
    return o;
}

C3DModel load(const std::string& text, const LoadOptions& opt) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});  // unknown materials warn
    auto b = bytesOf(text);
    C3DModel m = CObjModel(b, "test.obj", opt);
    m.validate();
    return m;
}

std::string loadError(const std::string& text, const LoadOptions& opt) {
    try {
        load(text, opt);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

// A file that uses everything whose meaning depends on earlier lines: state statements
// (o, g, usemtl, s, mtllib) between faces, polygons whose corners were defined far back,
// negative indices, all corner forms, faces with and without normals, points and lines,
// comments, blank lines, CRLF, leading blanks, a last line without a newline.
// std::mt19937's sequence is fixed by the standard, so a seed is the same file everywhere.
std::string stressObj(std::uint32_t seed, int lines) {
    std::mt19937 rng(seed);
    auto pick = [&](std::uint32_t n) { return std::uint32_t(rng() % n); };
    std::ostringstream o;
    o << "# stress " << seed << "\n";
    int nv = 0, nt = 0, nn = 0;
    auto coord = [&] { return double(int(pick(20001)) - 10000) / 1000.0; };
    auto index = [&](int count) {
        // Far back (to an early chunk), near, or counted back from here.
        const std::uint32_t how = pick(4);
        if (how == 0) return std::to_string(1 + int(pick(std::uint32_t(std::min(count, 4)))));
        if (how == 1) return std::to_string(count - int(pick(std::uint32_t(std::min(count, 8)))));
        return std::to_string(-1 - int(pick(std::uint32_t(std::min(count, 12)))));
    };
    const char* groups[] = {"g wall", "g floor", "o thing", "g", "o", "g wall"};
    const char* materials[] = {"usemtl red", "usemtl green", "usemtl blue", "usemtl", "usemtl nowhere"};
    const char* smooth[] = {"s off", "s 0", "s 1", "s 2", "s", "s 7"};
    for (int l = 0; l < lines; ++l) {
        const std::uint32_t what = pick(100);
        const char* eol = pick(10) == 0 ? "\r\n" : "\n";
        const char* lead = pick(12) == 0 ? "  \t" : "";
        if (what < 30 || nv < 3) {
            o << lead << "v " << coord() << ' ' << coord() << ' ' << coord();
            if (pick(8) == 0) o << " 0.5 0.5 0.5";  // a vertex colour
            ++nv;
        } else if (what < 38) {
            o << lead << "vt " << coord();
            if (pick(4)) o << ' ' << coord();
            ++nt;
        } else if (what < 44) {
            o << lead << "vn " << coord() << ' ' << coord() << ' ' << coord();
            ++nn;
        } else if (what < 80) {
            static const int corners[] = {3, 3, 3, 3, 4, 4, 5, 6, 8, 2, 1};
            const int k = corners[pick(11)];
            const bool t = nt > 0 && pick(2), n = nn > 0 && pick(2);
            o << lead << 'f';
            for (int c = 0; c < k; ++c) {
                o << ' ' << index(nv);
                if (t && n) o << '/' << index(nt) << '/' << index(nn);
                else if (t) o << '/' << index(nt);
                else if (n) o << "//" << index(nn);
            }
        } else if (what < 85) {
            o << groups[pick(6)];
        } else if (what < 90) {
            o << materials[pick(5)];
        } else if (what < 94) {
            o << smooth[pick(6)];
        } else if (what < 95) {
            o << (pick(2) ? "mtllib a.mtl" : "mtllib b.mtl");
        } else if (what < 97) {
            o << "# a comment f 1 2 3";
        } else if (what < 98) {
            o << "l 1 2";
        } else if (what < 99) {
            o << "vp 0.5";
        }  // else a blank line
        if (l + 1 < lines || pick(2)) o << eol;
    }
    return o.str();
}

// The number of the line that would follow `text`.
std::size_t lineOf(const std::string& text) { return std::size_t(std::count(text.begin(), text.end(), '\n')) + 1; }

// Chunk sizes from "every line its own chunk" to "one chunk".
constexpr std::size_t kChunkSizes[] = {1, 7, 33, 100, 512, 4096, std::size_t(1) << 24};

} // namespace

TEST(ObjParallel, StressFilesMatchSerialAtEveryChunkSize) {
    for (std::uint32_t seed = 1; seed <= 6; ++seed) {
        const std::string text = stressObj(seed, 3000);
        C3DModel serial;
        {
            ScopedThreads one("1");
            serial = load(text, withLibraries());
        }
        ASSERT_GT(serial.triangleCount(), 0u);
        for (const char* threads : {"1", "4"}) {
            ScopedThreads t(threads);
            for (std::size_t bytes : kChunkSizes) {
                SCOPED_TRACE("seed " + std::to_string(seed) + ", " + threads + " threads, chunks of " +
                             std::to_string(bytes) + " bytes");
                ASSERT_TRUE(chunkedTakes(text, bytes)) << "a well-formed file fell back to the serial parse";
                C3DModel parallel = load(text, withLibraries(bytes));
                expectSameModel(serial, parallel);
                if (HasFatalFailure()) return;
            }
        }
    }
}

TEST(ObjParallel, StateCarriesAcrossChunks) {
    // Every line its own chunk: each face's group, material and smoothing group come from
    // chunks before it, and the quad's corners from three chunks back.
    const std::string text = "mtllib a.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng wall\nusemtl red\n"
                             "s 1\nf 1 2 3 4\ng floor\nf -4 -3 -2\nusemtl green\nf 1 3 4\ng wall\n"
                             "usemtl red\ns off\nf 2 3 4\n";
    ScopedThreads t("2");
    ASSERT_TRUE(chunkedTakes(text, 1));
    C3DModel parallel = load(text, withLibraries(1));
    ASSERT_EQ(parallel.meshes.size(), 3u);  // (wall, red) twice is one mesh
    EXPECT_EQ(parallel.meshes[0].name, "wall");
    EXPECT_EQ(parallel.meshes[0].indices.size(), 9u);
    EXPECT_EQ(parallel.meshes[1].name, "floor");
    EXPECT_EQ(parallel.meshes[2].name, "floor");
    ScopedThreads one("1");
    expectSameModel(load(text, withLibraries()), parallel);
}

TEST(ObjParallel, ErrorsAreTheSerialOnes) {
    // Errors in a late chunk (and one in an earlier chunk too: the first is reported).
    const std::string body = stressObj(11, 2000) + "\n";
    const std::string badLine = "line " + std::to_string(lineOf(body)) + ":";
    const std::string bad[] = {
        "f 1 2 999999",       "f -999999 1 2",     "f 0 1 2",         "f 1/0 2 3",
        "v 1 nope 3",         "v 1 nan 3",         "vt 1e99 0",       "s x",
        "f 1/x 2 3",          "f 1a 2 3",          "f 1//x 2 3",      "vn 1 2",
    };
    ScopedThreads t("4");
    for (const std::string& line : bad) {
        SCOPED_TRACE(line);
        const std::string text = body + line + "\nf 1 2 3\n";
        std::string serial;
        {
            ScopedThreads one("1");
            serial = loadError(text, withLibraries());
        }
        EXPECT_NE(serial, "(no error)");
        EXPECT_NE(serial.find(badLine), std::string::npos) << serial;
        for (std::size_t bytes : kChunkSizes) {
            EXPECT_FALSE(chunkedTakes(text, bytes));
            EXPECT_EQ(loadError(text, withLibraries(bytes)), serial) << "chunks of " << bytes;
        }
    }
    // Two errors: the earlier one, in an earlier chunk, is the one reported.
    const std::string two = body + "f 1 2 0\n" + body + "v x\n";
    std::string serial;
    {
        ScopedThreads one("1");
        serial = loadError(two, withLibraries());
    }
    EXPECT_NE(serial.find(badLine), std::string::npos) << serial;
    for (std::size_t bytes : kChunkSizes) EXPECT_EQ(loadError(two, withLibraries(bytes)), serial);
}

TEST(ObjParallel, IndexDefinedOnlyAfterItsLine) {
    // Vertex 4 is defined after the face that uses it: in range for the file, not for the
    // line, so an error, whichever chunk holds the definition.
    const std::string text = "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\nv 0 1 0\nf 1 2 3\n";
    std::string serial;
    {
        ScopedThreads one("1");
        serial = loadError(text, {});
    }
    EXPECT_EQ(serial, "test.obj: line 4: vertex index 4 out of range (3 defined so far)");
    for (std::size_t bytes : kChunkSizes) {
        LoadOptions o;
        o.objChunkBytes = bytes;
        EXPECT_FALSE(chunkedTakes(text, bytes));
        EXPECT_EQ(loadError(text, o), serial);
    }
}

TEST(ObjParallel, CancelStopsTheChunkedParse) {
    std::ostringstream o;
    for (int i = 0; i < 100000; ++i) o << "v " << i << " 0 " << (i % 7) << "\n";
    for (int i = 1; i + 2 <= 100000; i += 2) o << "f " << i << ' ' << i + 1 << ' ' << i + 2 << "\n";
    const std::string text = o.str();
    std::atomic<bool> cancel{true};
    LoadOptions opt;
    opt.cancel = &cancel;
    opt.objChunkBytes = 64 << 10;
    ScopedThreads t("4");
    EXPECT_THROW(load(text, opt), LoadCancelled);
    std::atomic<float> progress{0.0f};
    cancel = false;
    opt.progress = &progress;
    EXPECT_EQ(load(text, opt).triangleCount(), 50000u - 1u);
    EXPECT_FLOAT_EQ(progress.load(), 1.0f);
}

TEST(ObjParallel, ChunksOnlyWherePaying) {
    LoadOptions automatic;
    {
        ScopedThreads one("1");
        EXPECT_EQ(detail::objChunkBytes(std::size_t(64) << 20, automatic), 0u);
    }
    ScopedThreads two("2");
    EXPECT_EQ(detail::objChunkBytes(std::size_t(100) << 10, automatic), 0u);
    const std::size_t big = std::size_t(8) << 20;
    EXPECT_GT(detail::objChunkBytes(big, automatic), 0u);
    EXPECT_LE(detail::objChunkBytes(big, automatic), big / 2);  // something to share
    LoadOptions forced;
    forced.objChunkBytes = 5;
    EXPECT_EQ(detail::objChunkBytes(10, forced), 5u);
}

namespace {

void sceneMatchesSerial(const std::filesystem::path& path) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    C3DModel serial;
    {
        ScopedThreads one("1");
        serial = loadModel(path);
    }
    std::string text;
    {
        std::ifstream f(path, std::ios::binary);
        std::ostringstream s;
        s << f.rdbuf();
        text = s.str();
    }
    for (const char* threads : {"2", "4"}) {
        ScopedThreads t(threads);
        SCOPED_TRACE(std::string(threads) + " threads, chunks as the loader picks");
        ASSERT_GT(detail::objChunkBytes(text.size(), {}), 0u);
        ASSERT_TRUE(chunkedTakes(text, detail::objChunkBytes(text.size(), {})));
        expectSameModel(serial, loadModel(path));
        if (::testing::Test::HasFatalFailure()) return;
    }
    ScopedThreads t("3");
    for (std::size_t bytes : {std::size_t(4096), std::size_t(100000)}) {
        SCOPED_TRACE("chunks of " + std::to_string(bytes) + " bytes");
        LoadOptions o;
        o.objChunkBytes = bytes;
        expectSameModel(serial, loadModel(path, o));
        if (::testing::Test::HasFatalFailure()) return;
    }
}

} // namespace

TEST(ObjParallel, SponzaMatchesSerial) {
    RTGI_REQUIRE_SCENE(p, "sponza/sponza.obj");
    sceneMatchesSerial(p);
}

TEST(ObjParallel, SibenikMatchesSerial) {
    RTGI_REQUIRE_SCENE(p, "sibenik/sibenik.obj");
    sceneMatchesSerial(p);
}

TEST(ObjParallel, BunnyMatchesSerial) {
    auto p = test::systemFile("/usr/share/glmark2/models/bunny.obj");
    if (!p) RTGI_SKIP_MISSING() << "glmark2-data absent: /usr/share/glmark2/models/bunny.obj";
    sceneMatchesSerial(*p);
}
