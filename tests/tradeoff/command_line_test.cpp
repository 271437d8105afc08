// rtgi-tradeoff's command line: every option in --help, errors naming the option (exit 2),
// options in any order. Nothing here renders: each run stops at its command line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "RunProgram.h"
#include "TestData.h"

namespace rtgi::test {
namespace {

const std::string kTradeoff = rtgi::test::tradeoffPath();

TEST(TradeoffCommandLine, HelpListsEveryOption) {
    auto help = runProgram(kTradeoff, {"--help"});
    EXPECT_EQ(help.exitCode, 0) << help.output;
    for (const char* option : {"--help", "--out", "--size", "--scenes", "--views", "--quick", "--threads", "--min-rays",
                               "--max-rays", "--target-error", "--warmup", "--frames", "--views-file", "--scenes-dir",
                               "--target-size", "--fit-only", "--integrate-only", "--cache", "--limit-rays",
                               "--baseline", "--compare", "--allow-load", "--layers-only", "--temporal-only", "--methods",
                               "--backend", "exit codes"})
        EXPECT_NE(help.output.find(option), std::string::npos) << option;
}

TEST(TradeoffCommandLine, BadOptionsAreUsageErrorsNamingTheOption) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
        {{"--out", "x", "--bogus"}, "--bogus"},
        {{"--frames", "3"}, "--out"},   // --out is required
        {{"--out", "x", "--size", "4x4"}, "--size"},
        {{"--out", "x", "--frames", "0"}, "--frames"},
        {{"--out", "x", "--scenes", ","}, "--scenes"},
        {{"--out", "x", "--min-rays", "100", "--max-rays", "50"}, "--max-rays"},
        {{"--out", "x", "--target-size", "4x4"}, "--target-size"},
        {{"--out", "x", "--limit-rays", "-1"}, "--limit-rays"},
        {{"--out", "x", "--fit-only", "--integrate-only"}, "--integrate-only"},
        {{"--out", "x", "--temporal-only", "--layers-only"}, "--layers-only"},
        {{"--out", "x", "--backend", "nowhere"}, "--backend"},
        {{"--compare", "new.json"}, "--baseline"},   // --compare needs a baseline
        {{"--out", "x", "--baseline", "old.json", "--compare", "new.json"}, "--compare"},   // and renders nothing
    };
    for (const auto& [args, named] : cases) {
        auto r = runProgram(kTradeoff, args);
        EXPECT_EQ(r.exitCode, 2) << named << ": " << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << named << ": " << r.output;
    }
}

// A full run makes the committed report: on a busy machine (RTGI_QUIET_LOAD=-1 makes
// any load one) it refuses before it makes anything, naming the load and the override.
// --quick, --fit-only, --layers-only, --temporal-only and --allow-load go on (here to the
// unknown scene's usage error).
TEST(TradeoffCommandLine, FullRunRefusesABusyMachine) {
    const auto out = outputDir("TradeoffCommandLine") / "busy";
    std::filesystem::remove_all(out);
    const std::vector<std::string> busy{"RTGI_QUIET_LOAD=-1"};
    // The unknown scene makes a run that is not refused (a break) stop at once, not run for hours.
    auto refused = runProgram(kTradeoff, {"--out", out.string(), "--scenes", "nowhere"}, busy);
    EXPECT_EQ(refused.exitCode, 1) << refused.output;
    EXPECT_NE(refused.output.find("the one-minute load average is"), std::string::npos) << refused.output;
    EXPECT_NE(refused.output.find("--allow-load"), std::string::npos) << refused.output;
    EXPECT_FALSE(std::filesystem::exists(out)) << "a refused run made " << out;
    for (const auto& extra : std::vector<std::vector<std::string>>{
             {"--quick"}, {"--fit-only"}, {"--layers-only"}, {"--temporal-only"}, {"--allow-load"}}) {
        std::vector<std::string> args{"--out", out.string(), "--scenes", "nowhere"};
        args.insert(args.end(), extra.begin(), extra.end());
        auto r = runProgram(kTradeoff, args, busy);
        EXPECT_EQ(r.output.find("load average"), std::string::npos) << extra[0] << ": " << r.output;
        EXPECT_NE(r.output.find("nowhere"), std::string::npos) << extra[0] << ": " << r.output;
    }
}

TEST(TradeoffCommandLine, OptionsComeInAnyOrder) {
    // The size check fires whether --out comes before or after it: the parse does not
    // depend on the order.
    for (auto args : std::vector<std::vector<std::string>>{{"--out", "x", "--size", "4x4"}, {"--size", "4x4", "--out", "x"}}) {
        auto r = runProgram(kTradeoff, args);
        EXPECT_EQ(r.exitCode, 2) << r.output;
        EXPECT_NE(r.output.find("rtgi-tradeoff: --size: each side must be 8 to 4096 pixels"), std::string::npos) << r.output;
    }
}

// A finished run compared with a baseline: the comparison on standard output, nothing
// rendered; runs of other --frames are refused (exit 2) saying so.
TEST(TradeoffCommandLine, CompareTwoFinishedRuns) {
    auto runJson = [](int frames, double linear) {
        nlohmann::json r = {{"scene", "cornell"}, {"view", 2}, {"width", 64}, {"method", "ssao"}, {"settings", "8 spl, no blur, r1, fp16, full"},
                            {"metrics", {{"psnrLinear", linear}, {"psnrSrgbVisibility", 20.0}}}};
        return nlohmann::json{{"tool", "rtgi-tradeoff"},
                              {"options", {{"timedFrames", frames}, {"warmupFrames", 2}, {"radiusFractions", {0.02, 0.05, 0.1}}}},
                              {"results", {r}}};
    };
    const std::filesystem::path dir = outputDir("tradeoff-compare");
    std::ofstream(dir / "old.json") << runJson(5, 15.0).dump();
    std::ofstream(dir / "new.json") << runJson(5, 14.5).dump();
    std::ofstream(dir / "other.json") << runJson(7, 15.0).dump();

    auto same = runProgram(kTradeoff, {"--baseline", (dir / "old.json").string(), "--compare", (dir / "new.json").string()});
    EXPECT_EQ(same.exitCode, 0) << same.output;
    EXPECT_NE(same.output.find("## Against the baseline"), std::string::npos) << same.output;
    EXPECT_NE(same.output.find("| 0 | 0 | 0 | 1 |"), std::string::npos) << same.output;
    EXPECT_NE(same.output.find("ssao: 8 spl, no blur, r1, fp16, full | -0.500 | +0.000 |"), std::string::npos) << same.output;

    auto other = runProgram(kTradeoff, {"--baseline", (dir / "old.json").string(), "--compare", (dir / "other.json").string()});
    EXPECT_EQ(other.exitCode, 2) << other.output;
    EXPECT_NE(other.output.find("--frames 7"), std::string::npos) << other.output;

    auto missing = runProgram(kTradeoff, {"--baseline", (dir / "absent.json").string(), "--compare", (dir / "new.json").string()});
    EXPECT_EQ(missing.exitCode, 1) << missing.output;
    EXPECT_NE(missing.output.find("absent.json: cannot open the baseline"), std::string::npos) << missing.output;
}

} // namespace
} // namespace rtgi::test
