#pragma once
// A run compared with an earlier one, measurement by measurement: how each PSNR moved. This is
// how a change shows that it made nothing less accurate (`rtgi-tradeoff --baseline FILE`):
//
//     const BaselineRun old = loadBaseline("docs/tradeoff/tradeoff.json");   // throws Error naming the file
//     if (auto why = baselineMismatch(old, {.warmupFrames = 2, .timedFrames = 5, .radiusFractions = f}))
//         refuse(*why);
//     const BaselineComparison c = compareWithBaseline(old, measurementsOf({&results, &targetResults}));
//     md << baselineMarkdown(c);   // counts, and the largest losses
//
// Two finished runs compare the same way, without rendering anything:
// `rtgi-tradeoff --baseline OLD.json --compare NEW.json` (loadBaseline reads both).
//
// A measurement is the same one when its scene, view, image size, method and settings text
// ("16 spl, blur, r1, fp32, half") agree. GTAO and the bitmask accumulate every frame a
// measurement renders, so two runs with different --frames or --warmup differ with no change
// to the code, and a radius index means another radius when the views file's fractions
// differ: baselineMismatch names such a difference, and the tool refuses the comparison.
#include <cstddef>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rtgi::tradeoff {

// What a comparison needs of the earlier run's tradeoff.json.
struct BaselineRun {
    std::string file;      // as given, for messages and the report
    std::string command;   // the command that made it
    struct Options {
        int warmupFrames = 0, timedFrames = 0;
        std::vector<double> radiusFractions;
    } options;
    struct Psnr {
        double linear = 0, srgb = 0;
    };
    using Measurements = std::map<std::string, Psnr>;   // by measurementKey
    Measurements measurements;
};

// Reads `file` (a tradeoff.json); throws Error naming the file, and the result's index
// where one lacks a field, on anything else.
BaselineRun loadBaseline(const std::filesystem::path& file);

// "cornell v2 256x256 gtao: 16 spl, blur, r1, fp32, half" for one entry of "results" or
// "targetResults"; throws Error when a field is missing.
std::string measurementKey(const nlohmann::json& result);

// The PSNRs of result entries, as loadBaseline keeps them: `lists` are arrays such as a
// run's "results" and "targetResults". Throws Error when an entry lacks a field.
BaselineRun::Measurements measurementsOf(const std::vector<const nlohmann::json*>& lists);

// Why `old` cannot be compared with a run of `now`'s options; empty when it can.
std::optional<std::string> baselineMismatch(const BaselineRun& old, const BaselineRun::Options& now);

struct BaselineChange {
    std::string key;
    double linear = 0, srgb = 0;   // dB, this run minus the baseline
};

// Each measurement of both runs counts once, by the worse of its two PSNR changes.
struct BaselineComparison {
    static constexpr double kUnchangedDb = 0.001;   // |change| at most this on both: unchanged
    static constexpr double kSmallLossDb = 0.01;    // a loss up to this: small
    std::string file, command;
    std::size_t matched = 0, onlyHere = 0, onlyInBaseline = 0;
    std::size_t unchanged = 0, better = 0, smallLoss = 0, loss = 0;   // loss: worse by more than kSmallLossDb
    std::vector<BaselineChange> largestLosses;   // the worst 10 losses beyond kUnchangedDb, worst first
};

BaselineComparison compareWithBaseline(const BaselineRun& old, const BaselineRun::Measurements& now);

std::string baselineMarkdown(const BaselineComparison& c);
nlohmann::json baselineJson(const BaselineComparison& c);

} // namespace rtgi::tradeoff
