// computeReferenceAO over G-buffers: accuracy per pixel, mask, invalid samples, thread
// independence, cache round trip and corruption, progress and cancellation.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "TestPaths.h"
#include "TestScenes.h"
#include "core/Error.h"
#include "core/Log.h"
#include "reference/ReferenceAO.h"
#include "reference/ReferenceCache.h"

using namespace rtgi::reference;
using rtgi::reference::test::Mesh;
using rtgi::reference::test::wallAO;
namespace fs = std::filesystem;

namespace {

const float kRadius = 1.0f;

ReferenceScene floorAndWall() {
    Mesh m;
    m.floor(100.0f);
    m.wall(0.0f, 100.0f);
    return m.build();
}

// Floor points at distance h = (x + 0.5) / width * 1.2 R from the wall, every row at a
// different y; the last column's pixels are background.
GBufferSamples wallGBuffer(int w, int h) {
    GBufferSamples g;
    g.width = w;
    g.height = h;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float dist = (float(x) + 0.5f) / float(w) * 1.2f * kRadius;
            g.position.push_back({-dist, float(y) * 0.37f - 1.0f, 0.0f});
            g.normal.push_back({0, 0, 2.0f}); // not unit length on purpose
            g.covered.push_back(x == w - 1 ? 0 : 1);
        }
    return g;
}

fs::path freshDir(const std::string& name) {
    const fs::path dir = rtgi::test::testOutputRoot() / "reference" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

struct CapturedLog {
    std::vector<std::string> warnings;
    rtgi::ScopedLogSink sink{[this](rtgi::LogLevel l, std::string_view m) {
        if (l == rtgi::LogLevel::Warning) warnings.emplace_back(m);
    }};
};

} // namespace

TEST(ReferenceImage, PixelsMatchAnalyticAnswer) {
    const ReferenceScene s = floorAndWall();
    const GBufferSamples g = wallGBuffer(24, 4);
    ReferenceOptions o;
    o.radius = kRadius;
    o.threads = 2;
    const ReferenceResult r = computeReferenceAO(s, g, o);
    ASSERT_EQ(r.status, ReferenceStatus::Complete);
    EXPECT_FALSE(r.fromCache);
    ASSERT_EQ(r.ao.size(), g.position.size());
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < r.ao.size(); ++i) {
        total += r.rays[i];
        if (!g.covered[i]) {
            EXPECT_EQ(r.rays[i], 0);
            EXPECT_EQ(r.ao[i], 0.0f);
            continue;
        }
        const double want = wallAO(-g.position[i].x, kRadius);
        EXPECT_NEAR(r.ao[i], want, 0.01) << "pixel " << i;
        EXPECT_GE(r.rays[i], 256);
        EXPECT_LE(r.rays[i], 2048);
        EXPECT_EQ(r.rays[i] % 256, 0);
        // Either the target was met or the budget ran out.
        EXPECT_TRUE(r.stdError[i] < 0.005f || r.rays[i] == 2048) << i;
        if (want == 0.0) {
            EXPECT_EQ(r.rays[i], 256) << "an open pixel should stop after one batch";
        }
    }
    EXPECT_EQ(total, r.totalRays);
    EXPECT_EQ(r.invalidPixels, 0u);
}

TEST(ReferenceImage, SameResultForAnyThreadCount) {
    const ReferenceScene s = floorAndWall();
    const GBufferSamples g = wallGBuffer(16, 5);
    ReferenceOptions o;
    o.radius = kRadius;
    o.maxRays = 512;
    o.threads = 1;
    const ReferenceResult one = computeReferenceAO(s, g, o);
    o.threads = 3;
    const ReferenceResult three = computeReferenceAO(s, g, o);
    EXPECT_EQ(one.ao, three.ao);
    EXPECT_EQ(one.rays, three.rays);
    EXPECT_EQ(one.key, three.key); // threads are not part of the key
}

TEST(ReferenceImage, MaskAndInvalidSamplesAreSkipped) {
    const ReferenceScene s = floorAndWall();
    GBufferSamples g = wallGBuffer(8, 2);
    g.covered.assign(g.covered.size(), 0);
    g.covered[3] = 1;
    g.covered[5] = 1;
    g.normal[5] = glm::vec3(0); // covered but unusable
    g.position[1] = glm::vec3(std::nanf("")); // not covered: never looked at
    ReferenceOptions o;
    o.radius = kRadius;
    CapturedLog log;
    const ReferenceResult r = computeReferenceAO(s, g, o);
    EXPECT_EQ(r.invalidPixels, 1u);
    EXPECT_EQ(log.warnings.size(), 1u);
    for (std::size_t i = 0; i < r.rays.size(); ++i) EXPECT_EQ(r.rays[i] != 0, i == 3) << i;
    EXPECT_GT(r.ao[3], 0.0f);
}

TEST(ReferenceImage, FromRGBAReadsAlphaAsCoverage) {
    const std::vector<float> pos = {1, 2, 3, 1, 4, 5, 6, 0};
    const std::vector<float> nrm = {0, 0, 1, 0, 0, 1, 0, 0};
    const GBufferSamples g = GBufferSamples::fromRGBA(2, 1, pos, nrm);
    EXPECT_EQ(g.position[1], glm::vec3(4, 5, 6));
    EXPECT_EQ(g.covered, (std::vector<std::uint8_t>{1, 0}));
    const std::vector<std::uint8_t> mask = {0, 1};
    EXPECT_EQ(GBufferSamples::fromRGBA(2, 1, pos, nrm, mask).covered, mask);
    EXPECT_THROW(GBufferSamples::fromRGBA(3, 1, pos, nrm), rtgi::Error);
}

TEST(ReferenceImage, RejectsBadOptions) {
    const ReferenceScene s = floorAndWall();
    const GBufferSamples g = wallGBuffer(4, 1);
    ReferenceOptions o;
    o.radius = 0;
    EXPECT_THROW(computeReferenceAO(s, g, o), rtgi::Error);
    o.radius = 1;
    o.maxRays = 100; // below minRays
    EXPECT_THROW(computeReferenceAO(s, g, o), rtgi::Error);
    GBufferSamples bad = g;
    bad.normal.pop_back();
    EXPECT_THROW(computeReferenceAO(s, bad, ReferenceOptions{}), rtgi::Error);
}

TEST(ReferenceImage, CacheRoundTripAndCorruption) {
    const ReferenceScene s = floorAndWall();
    const GBufferSamples g = wallGBuffer(12, 3);
    ReferenceOptions o;
    o.radius = kRadius;
    o.maxRays = 512;
    o.cacheDir = freshDir("cache");

    const ReferenceResult first = computeReferenceAO(s, g, o);
    ASSERT_FALSE(first.fromCache);
    const fs::path file = referenceCachePath(o.cacheDir, first.key);
    ASSERT_TRUE(fs::exists(file));
    for (const auto& e : fs::directory_iterator(o.cacheDir)) EXPECT_EQ(e.path(), file) << "temporary file left behind";

    const ReferenceResult second = computeReferenceAO(s, g, o);
    EXPECT_TRUE(second.fromCache);
    EXPECT_EQ(second.status, ReferenceStatus::Complete);
    EXPECT_EQ(second.ao, first.ao);
    EXPECT_EQ(second.stdError, first.stdError);
    EXPECT_EQ(second.rays, first.rays);
    EXPECT_EQ(second.totalRays, first.totalRays);

    // Another radius is another key.
    ReferenceOptions other = o;
    other.radius = 0.5f;
    EXPECT_NE(referenceCacheKey(s, g, other), first.key);

    // One flipped byte in the payload: checksum mismatch, warned about, recomputed.
    {
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(100);
        char c = 0;
        f.seekg(100);
        f.read(&c, 1);
        c ^= 0x10;
        f.seekp(100);
        f.write(&c, 1);
    }
    {
        CapturedLog log;
        const ReferenceResult again = computeReferenceAO(s, g, o);
        EXPECT_FALSE(again.fromCache);
        EXPECT_EQ(again.ao, first.ao);
        ASSERT_EQ(log.warnings.size(), 1u);
        EXPECT_NE(log.warnings[0].find("checksum"), std::string::npos) << log.warnings[0];
    }
    // The recomputation rewrote a good file.
    EXPECT_TRUE(computeReferenceAO(s, g, o).fromCache);

    // Truncated, then garbage: ignored as well.
    fs::resize_file(file, 40);
    {
        CapturedLog log;
        EXPECT_FALSE(computeReferenceAO(s, g, o).fromCache);
        EXPECT_EQ(log.warnings.size(), 1u);
    }
    {
        std::ofstream f(file, std::ios::binary | std::ios::trunc);
        f << std::string(fs::file_size(file) + 1000, 'x');
    }
    {
        CapturedLog log;
        EXPECT_FALSE(computeReferenceAO(s, g, o).fromCache);
        EXPECT_EQ(log.warnings.size(), 1u);
    }
}

// The reader on bytes in memory (parseReferenceCache, what fuzz/fuzz_refcache.cpp drives):
// a stored file's bytes read back; a 0 x 0 image, which once gave memcpy a null pointer
// (found by the fuzzer under UBSan), reads as an empty result; sizes whose byte count
// does not fit a size_t are refused before anything is allocated.
TEST(ReferenceImage, CacheBytesFromMemory) {
    const fs::path dir = freshDir("cache-memory");
    auto bytesOf = [](const fs::path& f) {
        std::ifstream in(f, std::ios::binary);
        return std::vector<unsigned char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    };
    ReferenceResult r;
    r.width = 2;
    r.height = 1;
    r.key = {7, 9};
    r.ao = {0.25f, 1.0f};
    r.stdError = {0.01f, 0.0f};
    r.rays = {64, 256};
    storeReferenceCache(dir / "two.rtgiref", r);
    ReferenceResult back;
    ASSERT_TRUE(parseReferenceCache(bytesOf(dir / "two.rtgiref"), "two", r.key, 2, 1, back));
    EXPECT_EQ(back.ao, r.ao);
    EXPECT_EQ(back.rays, r.rays);
    EXPECT_TRUE(back.fromCache);

    ReferenceResult empty;
    empty.key = {1, 2};
    storeReferenceCache(dir / "empty.rtgiref", empty);
    ReferenceResult none;
    ASSERT_TRUE(loadReferenceCache(dir / "empty.rtgiref", empty.key, 0, 0, none));
    EXPECT_TRUE(none.ao.empty() && none.stdError.empty() && none.rays.empty());

    CapturedLog log;
    EXPECT_FALSE(parseReferenceCache(bytesOf(dir / "two.rtgiref"), "huge", r.key, 0x7FFFFFFF, 0x7FFFFFFF, back));
    ASSERT_EQ(log.warnings.size(), 1u);
    EXPECT_NE(log.warnings[0].find("huge: size 100 bytes, expected more than fits in memory"), std::string::npos)
        << log.warnings[0];
}

TEST(ReferenceImage, ProgressReportsAndCancels) {
    const ReferenceScene s = floorAndWall();
    {
        const GBufferSamples g = wallGBuffer(16, 4);
        ReferenceOptions o;
        o.radius = kRadius;
        o.maxRays = 512;
        std::vector<float> seen;
        o.progress = [&](float f) {
            seen.push_back(f);
            return true;
        };
        EXPECT_EQ(computeReferenceAO(s, g, o).status, ReferenceStatus::Complete);
        ASSERT_FALSE(seen.empty());
        EXPECT_EQ(seen.back(), 1.0f);
        for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
    }
    // Large enough to take seconds; the first progress call (about 50 ms in) cancels.
    const GBufferSamples big = wallGBuffer(256, 128);
    ReferenceOptions o;
    o.radius = kRadius;
    o.threads = 2;
    o.cacheDir = freshDir("cancel");
    int calls = 0;
    o.progress = [&](float) {
        ++calls;
        return false;
    };
    const ReferenceResult r = computeReferenceAO(s, big, o);
    EXPECT_EQ(r.status, ReferenceStatus::Cancelled);
    EXPECT_EQ(calls, 1);
    EXPECT_LT(r.seconds, 2.0);
    std::size_t notReached = 0;
    for (std::size_t i = 0; i < r.rays.size(); ++i) notReached += big.covered[i] && r.rays[i] == 0;
    EXPECT_GT(notReached, 0u);
    EXPECT_TRUE(fs::is_empty(o.cacheDir)) << "a cancelled result must not be cached";
}
