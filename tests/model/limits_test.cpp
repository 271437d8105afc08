// Declared sizes far beyond what a file holds: counts in the billions, a face of a million
// corners, a texture of 65,536 x 65,536 pixels. Each case runs in a child under an
// address-space cap (BoundedChild.h), so a loader that sized a buffer by the declaration
// fails here by running out of memory; each asserts the message names the file and what
// is wrong.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>

#include "BoundedChild.h"
#include "TestData.h"
#include "Writers.h"
#include "core/Error.h"
#include "core/Log.h"
#include "model/Image.h"
#include "model/LoadLimits.h"
#include "model/ModelFactory.h"

using namespace rtgi;
namespace fs = std::filesystem;

namespace {

fs::path writeFile(const std::string& name, const test::Bytes& bytes) {
    fs::path p = test::outputDir("limits") / name;
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    return p;
}

void set32(test::Bytes& b, std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::byte((v >> (8 * i)) & 0xFF);
}

// Loads `p` in a bounded child; the load must fail with rtgi::Error naming the file and
// saying `what`.
void expectRefused(const fs::path& p, const std::string& what) {
    auto r = test::runBounded([&] {
        C3DModel m = loadModel(p);
        return std::to_string(m.triangleCount()) + " triangles";
    });
    ASSERT_EQ(r.outcome, test::Outcome::Error) << r;
    EXPECT_NE(r.text.find(p.string()), std::string::npos) << r;
    EXPECT_NE(r.text.find(what), std::string::npos) << "expected '" << what << "' in: " << r;
}

// One MD2 header field (its index among the 17 int32s) and what the loader must say.
struct Md2Case {
    const char* field;
    int index;
    std::uint32_t value;
    const char* says;
};

} // namespace

#ifndef RTGI_TEST_SHADOW_MEMORY
// The harness itself: under the cap, an allocation of 8 GiB (never touched, so without
// the cap it would succeed on an overcommitting kernel) fails as out of memory. Sanitizer
// builds run without the cap (BoundedChild.h), so there is nothing to check there.
TEST(Limits, CapTurnsAnUnboundedAllocationIntoAFailure) {
    auto r = test::runBounded([] {
        std::unique_ptr<char[]> p(new char[std::size_t(8) << 30]);
        // Used, so the compiler may not elide the allocation.
        static char* volatile keep;
        keep = p.get();
        return std::string("allocated at ") + std::to_string(reinterpret_cast<std::uintptr_t>(keep));
    });
    EXPECT_TRUE(r.capped);
    EXPECT_EQ(r.outcome, test::Outcome::OutOfMemory) << r;
}
#endif

TEST(Limits, Md2HeaderCountsInTheBillions) {
    const Md2Case cases[] = {
        {"skins", 5, 2000000000u, "skin count 2000000000 outside 0..32"},
        {"vertices", 6, 2000000000u, "vertex count 2000000000 outside 0..2048"},
        {"texcoords", 7, 2000000000u, "texture coordinate count 2000000000 outside"},
        {"triangles", 8, 2000000000u, "triangle count 2000000000 outside 0..4096"},
        // 4e9 does not fit an int32: it reads as a negative count.
        {"triangles4e9", 8, 4000000000u, "triangle count -294967296 outside"},
        {"glcommands", 9, 2000000000u, "GL command count 2000000000 outside"},
        {"frames", 10, 1000000000u, "frame count 1000000000 outside 0..1024"},
        // Counts within the limits whose sections cannot fit the file.
        {"framesize", 4, 0x7FFFFFFFu, "runs past the end of the file"},
        {"frameoffset", 14, 0x7FFFFFF0u, "runs past the end of the file"},
    };
    for (const Md2Case& c : cases) {
        SCOPED_TRACE(c.field);
        test::Bytes b = test::makeMd2();
        set32(b, 4 * std::size_t(c.index), c.value);
        expectRefused(writeFile(std::string("md2-") + c.field + ".md2", b), c.says);
    }
}

TEST(Limits, Md2AtItsLimitsLoads) {
    test::Md2Spec s;
    s.numXyz = limits::kMd2MaxVertices;
    s.numSt = limits::kMd2MaxVertices;
    s.numTris = limits::kMd2MaxTriangles;
    s.numFrames = 4;
    const fs::path p = writeFile("md2-at-limits.md2", test::makeMd2(s));
    auto r = test::runBounded([&] { return std::to_string(loadModel(p).triangleCount()); });
    ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
    EXPECT_EQ(r.text, std::to_string(limits::kMd2MaxTriangles));
}

TEST(Limits, ThreeDsChunkLengthsAndCounts) {
    const test::Bytes good = test::make3ds();
    // make3ds: main chunk (6 bytes), version chunk 0x0002 (10 bytes), then the editor.
    ASSERT_EQ(std::uint8_t(good[16]), 0x3D);
    ASSERT_EQ(std::uint8_t(good[17]), 0x3D);
    {
        test::Bytes b = good;
        set32(b, 18, 0xFFFFFFF0u);  // the editor chunk claims 4 GiB
        expectRefused(writeFile("3ds-editor-4g.3ds", b), "chunk 0x3D3D length 4294967280 runs past its parent");
    }
    {
        // The vertex list (chunk 0x4110 of 4 vertices: 6 + 2 + 48 bytes) claims 65,535.
        test::Bytes b = good;
        std::size_t at = 0;
        for (std::size_t i = 0; i + 8 < b.size() && !at; ++i)
            if (std::uint8_t(b[i]) == 0x10 && std::uint8_t(b[i + 1]) == 0x41 && std::uint8_t(b[i + 2]) == 56 &&
                std::uint8_t(b[i + 6]) == 4)
                at = i;
        ASSERT_NE(at, 0u) << "vertex chunk not found";
        b[at + 6] = std::byte{0xFF};
        b[at + 7] = std::byte{0xFF};
        expectRefused(writeFile("3ds-vertices-65535.3ds", b), "vertex count 65535 exceeds its chunk");
    }
    {
        // Some writers put a main length beyond the file; that one is clamped and loads.
        test::Bytes b = good;
        set32(b, 2, 0xFFFFFFFFu);
        const fs::path p = writeFile("3ds-main-4g.3ds", b);
        auto r = test::runBounded([&] { return std::to_string(loadModel(p).triangleCount()); });
        ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
        EXPECT_EQ(r.text, "2");
    }
}

// Two million empty mesh chunks, 6 bytes each: a mesh that gets no data must cost
// nothing, or the 12 MB file would take a few hundred bytes a chunk. The cap here is
// 256 MiB above what the process maps.
TEST(Limits, ThreeDsEmptyMeshChunksCostNothing) {
    constexpr int n = 2000000;
    test::Bytes meshes;
    test::putStr(meshes, "o");
    const test::Bytes empty = test::chunk(0x4100, {});
    meshes.resize(2 + empty.size() * std::size_t(n));
    for (std::size_t at = 2; at < meshes.size(); at += empty.size()) std::memcpy(&meshes[at], empty.data(), empty.size());
    const fs::path p = writeFile("3ds-empty-meshes.3ds", test::chunk(0x4D4D, test::chunk(0x3D3D, test::chunk(0x4000, meshes))));
    auto r = test::runBounded([&] {
        C3DModel m = loadModel(p);
        return std::to_string(m.meshes.size()) + " meshes";
    }, std::size_t(256) << 20);
    ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
    EXPECT_EQ(r.text, "0 meshes");
}

TEST(Limits, ObjIndexInTheBillions) {
    const fs::path p = writeFile("obj-index-4e9.obj", test::bytesOf("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4000000000\n"));
    expectRefused(p, "line 4");
    expectRefused(p, "vertex index 4000000000 out of range (3 defined so far)");
}

// A convex face of a million corners on a circle: it loads (fanned from its first
// corner: linear time, memory a small multiple of the file) to exactly n - 2 triangles,
// through the serial parse and the chunked one.
TEST(Limits, ObjFaceOfAMillionCorners) {
    constexpr int n = 1000000;
    const fs::path p = test::outputDir("limits") / "million-corners.obj";
    {
        std::string text;
        text.reserve(std::size_t(n) * 40);
        char line[64];
        for (int i = 0; i < n; ++i) {
            const double a = 2.0 * M_PI * double(i) / double(n);
            text.append(line, std::size_t(std::snprintf(line, sizeof line, "v %.7f %.7f 0\n", std::cos(a), std::sin(a))));
        }
        text += "f";
        for (int i = 1; i <= n; ++i) text.append(line, std::size_t(std::snprintf(line, sizeof line, " %d", i)));
        text += "\n";
        std::ofstream(p, std::ios::binary) << text;
    }
    for (std::size_t chunkBytes : {std::size_t(0), std::size_t(1) << 16}) {
        SCOPED_TRACE(chunkBytes ? "chunked parse" : "parse as the loader decides");
        auto r = test::runBounded([&] {
            LoadOptions opt;
            opt.objChunkBytes = chunkBytes;
            C3DModel m = loadModel(p, opt);
            return std::to_string(m.triangleCount());
        });
        ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
        EXPECT_EQ(r.text, std::to_string(n - 2));
        RecordProperty(chunkBytes ? "chunked_seconds" : "seconds", std::to_string(r.seconds));
    }
}

namespace {

std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

void putBig32(std::vector<std::uint8_t>& b, std::uint32_t v) {
    for (int i = 3; i >= 0; --i) b.push_back(std::uint8_t(v >> (8 * i)));
}

void pngChunk(std::vector<std::uint8_t>& png, const char type[4], const std::vector<std::uint8_t>& data) {
    putBig32(png, std::uint32_t(data.size()));
    std::vector<std::uint8_t> body(type, type + 4);
    body.insert(body.end(), data.begin(), data.end());
    png.insert(png.end(), body.begin(), body.end());
    putBig32(png, crc32(body.data(), body.size()));
}

// The zlib stream of `raw` in one stored (uncompressed) deflate block; raw < 64 KiB.
std::vector<std::uint8_t> zlibStored(const std::vector<std::uint8_t>& raw) {
    const auto n = std::uint16_t(raw.size());
    std::vector<std::uint8_t> z = {0x78, 0x01, 0x01, std::uint8_t(n), std::uint8_t(n >> 8),
                                   std::uint8_t(~n), std::uint8_t(std::uint16_t(~n) >> 8)};
    z.insert(z.end(), raw.begin(), raw.end());
    std::uint32_t a = 1, s = 0;
    for (std::uint8_t c : raw) {
        a = (a + c) % 65521;
        s = (s + a) % 65521;
    }
    putBig32(z, s << 16 | a);
    return z;
}

// A PNG declaring width x height RGBA pixels, with correct CRCs. With `pixels` (small
// sizes only) it holds them all (black, transparent) and decodes; without, its one
// compressed stream is empty, as in a crafted file.
test::Bytes pngDeclaring(std::uint32_t width, std::uint32_t height, bool pixels = false) {
    std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<std::uint8_t> ihdr;
    putBig32(ihdr, width);
    putBig32(ihdr, height);
    ihdr.insert(ihdr.end(), {8, 6, 0, 0, 0});  // 8 bits, RGBA, deflate, no filter, no interlace
    pngChunk(png, "IHDR", ihdr);
    // Each row: filter type 0, then 4 bytes a pixel.
    const std::size_t raw = pixels ? std::size_t(height) * (1 + 4 * std::size_t(width)) : 0;
    pngChunk(png, "IDAT", zlibStored(std::vector<std::uint8_t>(raw, 0)));
    pngChunk(png, "IEND", {});
    test::Bytes b(png.size());
    std::memcpy(b.data(), png.data(), png.size());
    return b;
}

// An uncompressed 32-bit TGA header of width x height (TGA's sides are 16-bit) and no pixels.
test::Bytes tgaDeclaring(std::uint16_t width, std::uint16_t height) {
    test::Bytes b(18, std::byte{0});
    b[2] = std::byte{2};  // uncompressed true colour
    b[12] = std::byte(width & 0xFF);
    b[13] = std::byte(width >> 8);
    b[14] = std::byte(height & 0xFF);
    b[15] = std::byte(height >> 8);
    b[16] = std::byte{32};
    b[17] = std::byte{8};  // 8 alpha bits
    return b;
}

// loadImage in a bounded child: "fallback WxH | warning text".
test::BoundedResult loadImageBounded(const fs::path& p) {
    return test::runBounded([&] {
        std::string warnings;
        ScopedLogSink capture([&](LogLevel l, std::string_view m) {
            if (l == LogLevel::Warning) warnings.append(m).append("\n");
        });
        CImage img = loadImage(p);
        return std::string(img.fallback ? "fallback " : "decoded ") + std::to_string(img.width) + "x" +
               std::to_string(img.height) + " | " + warnings;
    });
}

void expectFallbackNaming(const fs::path& p, const std::string& size) {
    auto r = loadImageBounded(p);
    ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
    EXPECT_EQ(r.text.rfind("fallback 64x64 | ", 0), 0u) << r;
    EXPECT_NE(r.text.find(p.string()), std::string::npos) << r;
    EXPECT_NE(r.text.find(size), std::string::npos) << "expected '" << size << "' in: " << r;
}

} // namespace

// A texture that cannot be used never fails a model load (Image.h): the fallback checker
// stands in, and the warning names the file and the size. Nothing is decoded.
TEST(Limits, TextureOf65536SquaredIsRefusedBeforeDecoding) {
    expectFallbackNaming(writeFile("huge.png", pngDeclaring(65536, 65536)), "size 65536x65536 is outside 1..16384");
    expectFallbackNaming(writeFile("wide.png", pngDeclaring(65536, 1)), "size 65536x1 is outside");
    expectFallbackNaming(writeFile("huge.tga", tgaDeclaring(65535, 65535)), "size 65535x65535 is outside");
    expectFallbackNaming(writeFile("over.png", pngDeclaring(limits::kMaxTextureSide + 1, 16)), "size 16385x16 is outside");
}

// The crafted files are sound PNGs: with its pixels the same writer's file decodes, so
// the refusals above are the size check's, not a reader rejecting a malformed file.
TEST(Limits, CraftedPngDecodesWithinTheLimit) {
    auto r = loadImageBounded(writeFile("small.png", pngDeclaring(5, 3, true)));
    ASSERT_EQ(r.outcome, test::Outcome::Returned) << r;
    EXPECT_EQ(r.text, "decoded 5x3 | ");
}
