// rtgi-tradeoff's command line: every option in --help, errors naming the option (exit 2),
// options in any order. Nothing here renders: each run stops at its command line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "RunProgram.h"

namespace rtgi::test {
namespace {

const std::string kTradeoff = RTGI_TRADEOFF_EXE;

TEST(TradeoffCommandLine, HelpListsEveryOption) {
    auto help = runProgram(kTradeoff, {"--help"});
    EXPECT_EQ(help.exitCode, 0) << help.output;
    for (const char* option : {"--help", "--out", "--size", "--scenes", "--views", "--quick", "--threads", "--min-rays",
                               "--max-rays", "--target-error", "--warmup", "--frames", "--views-file", "--scenes-dir",
                               "--target-size", "--fit-only", "--integrate-only", "--cache", "--limit-rays",
                               "exit codes"})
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
    };
    for (const auto& [args, named] : cases) {
        auto r = runProgram(kTradeoff, args);
        EXPECT_EQ(r.exitCode, 2) << named << ": " << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << named << ": " << r.output;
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

} // namespace
} // namespace rtgi::test
