// Comparing a tradeoff run with a baseline run (apps/tradeoff/Baseline.h) on small made-up
// runs: each measurement lands in the right class, the losses are listed worst first, runs
// that cannot be compared are refused with the reason, and bad files name themselves.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "Baseline.h"
#include "JsonFile.h"
#include "TestData.h"
#include "core/Error.h"

namespace rtgi::tradeoff {
namespace {

using nlohmann::json;

json result(const std::string& method, const std::string& settings, json linear, json srgb) {
    return {{"scene", "cornell"}, {"view", 2}, {"width", 64}, {"method", method}, {"settings", settings},
            {"metrics", {{"psnrLinear", linear}, {"psnrSrgbVisibility", srgb}}}};
}

json run(json results, int frames = 5, int warmup = 2) {
    return {{"tool", "rtgi-tradeoff"},
            {"command", "rtgi-tradeoff --out x"},
            {"options", {{"timedFrames", frames}, {"warmupFrames", warmup}, {"radiusFractions", {0.02, 0.05, 0.1}}}},
            {"results", results},
            {"targetResults", json::array()}};
}

std::filesystem::path write(const std::string& name, const json& j) {
    const std::filesystem::path p = test::outputDir("tradeoff-baseline") / name;
    std::ofstream(p) << j.dump();
    return p;
}

std::string errorOf(const std::filesystem::path& file) {
    try {
        loadBaseline(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(TradeoffBaseline, EachMeasurementCountsOnceByItsWorseChange) {
    const BaselineRun old = loadBaseline(write("old.json", run({result("ssao", "a", 20.0, 25.0), result("ssao", "b", 20.0, 25.0),
                                                                 result("ssao", "c", 20.0, 25.0), result("ssao", "d", 20.0, 25.0),
                                                                 result("ssao", "e", 20.0, 25.0), result("gtao", "gone", 1.0, 1.0)})));
    const json now = json::array({result("ssao", "a", 20.0005, 24.9995),  // unchanged
                                  result("ssao", "b", 20.2, 25.0),        // better
                                  result("ssao", "c", 20.5, 24.995),      // a small loss on sRGB outweighs the linear gain
                                  result("ssao", "d", 19.9, 25.1),        // a loss
                                  result("ssao", "e", 19.98, 25.0),       // a smaller loss
                                  result("bitmask", "new", 1.0, 1.0)});
    const BaselineComparison c = compareWithBaseline(old, measurementsOf({&now}));
    EXPECT_EQ(c.matched, 5u);
    EXPECT_EQ(c.onlyHere, 1u);
    EXPECT_EQ(c.onlyInBaseline, 1u);
    EXPECT_EQ(c.unchanged, 1u);
    EXPECT_EQ(c.better, 1u);
    EXPECT_EQ(c.smallLoss, 1u);
    EXPECT_EQ(c.loss, 2u);
    ASSERT_EQ(c.largestLosses.size(), 3u);
    EXPECT_NE(c.largestLosses[0].key.find("ssao: d"), std::string::npos) << c.largestLosses[0].key;
    EXPECT_NEAR(c.largestLosses[0].linear, -0.1, 1e-9);
    EXPECT_NE(c.largestLosses[1].key.find("ssao: e"), std::string::npos);
    EXPECT_NE(c.largestLosses[2].key.find("ssao: c"), std::string::npos);

    const std::string md = baselineMarkdown(c);
    EXPECT_NE(md.find("| 1 | 1 | 1 | 2 |"), std::string::npos) << md;
    EXPECT_NE(md.find("cornell v2 64x64 ssao: d | -0.100 | +0.100 |"), std::string::npos) << md;
    EXPECT_EQ(baselineJson(c)["loss"], 2);
}

TEST(TradeoffBaseline, IdenticalImagesCompareAsEqualNotAsNaN) {
    // The tool writes an infinite PSNR (identical images) as null.
    const BaselineRun old = loadBaseline(write("inf.json", run({result("ssao", "a", nullptr, nullptr)})));
    const json now = json::array({result("ssao", "a", nullptr, nullptr)});
    const BaselineComparison c = compareWithBaseline(old, measurementsOf({&now}));
    EXPECT_EQ(c.unchanged, 1u);
    EXPECT_NE(baselineMarkdown(c).find("No measurement is less accurate"), std::string::npos);
}

TEST(TradeoffBaseline, OtherFramesOrRadiiAreRefusedWithTheReason) {
    const BaselineRun old = loadBaseline(write("frames.json", run({result("ssao", "a", 20.0, 25.0)}, 5, 2)));
    EXPECT_FALSE(baselineMismatch(old, {2, 5, {0.02, 0.05, 0.1}}));
    const auto frames = baselineMismatch(old, {3, 7, {0.02, 0.05, 0.1}});
    ASSERT_TRUE(frames);
    EXPECT_NE(frames->find("--frames 5 --warmup 2"), std::string::npos) << *frames;
    EXPECT_NE(frames->find("--frames 7 --warmup 3"), std::string::npos) << *frames;
    const auto radii = baselineMismatch(old, {2, 5, {0.02, 0.04, 0.1}});
    ASSERT_TRUE(radii);
    EXPECT_NE(radii->find("radiusFractions"), std::string::npos) << *radii;
}

TEST(TradeoffBaseline, BadFilesNameThemselvesAndThePlace) {
    const std::filesystem::path dir = test::outputDir("tradeoff-baseline");
    std::ofstream(dir / "text.json") << "# not json";
    EXPECT_NE(errorOf(dir / "text.json").find("text.json: not JSON"), std::string::npos) << errorOf(dir / "text.json");
    EXPECT_NE(errorOf(dir / "absent.json").find("absent.json: cannot open"), std::string::npos);

    json other = run({result("ssao", "a", 20.0, 25.0)});
    other["tool"] = "something-else";
    EXPECT_NE(errorOf(write("other.json", other)).find("not an rtgi-tradeoff"), std::string::npos);

    json incomplete = run({result("ssao", "a", 20.0, 25.0), result("ssao", "b", 20.0, 25.0)});
    incomplete["results"][1].erase("settings");
    const std::string e = errorOf(write("incomplete.json", incomplete));
    EXPECT_NE(e.find("incomplete.json: results[1]"), std::string::npos) << e;
    EXPECT_NE(e.find("settings"), std::string::npos) << e;

    EXPECT_NE(errorOf(write("empty.json", run(json::array()))).find("no results"), std::string::npos);

    // Truncated: a run cut off part-way, as an interrupted copy leaves it.
    const std::string whole = run({result("ssao", "a", 20.0, 25.0)}).dump();
    std::ofstream(dir / "truncated.json") << whole.substr(0, whole.size() / 2);
    EXPECT_NE(errorOf(dir / "truncated.json").find("truncated.json: not JSON"), std::string::npos) << errorOf(dir / "truncated.json");
    // Valid JSON of another shape.
    std::ofstream(dir / "array.json") << "[1, 2, 3]";
    EXPECT_NE(errorOf(dir / "array.json").find("array.json: not an rtgi-tradeoff"), std::string::npos) << errorOf(dir / "array.json");
}

TEST(TradeoffBaseline, AFileLargerThanTheLimitIsRefusedUnread) {
    const std::filesystem::path p = write("large.json", run({result("ssao", "a", 20.0, 25.0)}));
    const auto size = std::filesystem::file_size(p);
    EXPECT_NO_THROW(readJsonFile(p, "the baseline", size));
    try {
        readJsonFile(p, "the baseline", size - 1);
        FAIL() << "read a file over the limit";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("large.json: " + std::to_string(size) + " bytes, more than the"), std::string::npos) << e.what();
    }
    // The committed full run is far inside the limit.
    const std::filesystem::path fullRun = rtgi::test::sourceDir() / "docs/tradeoff/tradeoff.json";
    EXPECT_GT(kMaxJsonFileBytes, 20u * std::filesystem::file_size(fullRun));
}

} // namespace
} // namespace rtgi::tradeoff
