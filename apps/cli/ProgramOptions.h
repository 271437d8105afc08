#pragma once
// The command line of every rtgi program, through CLI11: one look for --help and for
// errors, and the value checks more than one program needs.
//
//     CLI::App app{"Real-time ambient occlusion demo.", "rtgi-demo"};
//     rtgi::cli::setUp(app);
//     app.add_option("--radius", radius, "AO radius")->check(rtgi::cli::positive());
//     app.add_option("--size", size, "frame size")->check(rtgi::cli::sizeWxH(1, 16384));
//     if (auto exit = rtgi::cli::parse(app, argc, argv)) return *exit;
//     const rtgi::cli::Size s = rtgi::cli::toSize(size);   // checked above, cannot fail
//
// Options come in any order; given twice, the last one counts. parse prints --help to
// stdout (exit 0), and a bad command line as "PROGRAM: what is wrong" followed by the
// help to stderr (exit kUsageExit). Checks that need several options at once go in the
// `check` callback of parse and throw usageError.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace rtgi::cli {

constexpr int kUsageExit = 2;

// Lower-case labels ("usage:", "options:"), -h/--help as "this text", last one counts.
void setUp(CLI::App& app);

// Parses; std::nullopt when the program should go on, else the exit code to return.
std::optional<int> parse(CLI::App& app, int argc, char** argv, const std::function<void()>& check = {});

// A bad command line found after parsing (e.g. two options that exclude each other).
[[noreturn]] void usageError(const std::string& message);

// A finite number for which `ok` holds; `what` ends the message "must be ...". CLI11's
// own number checks let "inf" through and print their bounds as 300-digit numbers.
CLI::Validator number(std::function<bool(double)> ok, const std::string& what);
CLI::Validator positive();      // finite, > 0
CLI::Validator nonNegative();   // finite, >= 0
CLI::Validator atLeast(double min);

// WxH with each side in [minSide, maxSide] pixels.
struct Size {
    std::uint32_t width = 0, height = 0;
};
CLI::Validator sizeWxH(std::uint32_t minSide, std::uint32_t maxSide);
Size toSize(const std::string& wxh);   // a text sizeWxH accepted
// An option `name` taking WxH (each side 1 to 16384) into width and height.
CLI::Option* addSizeOption(CLI::App& app, const std::string& name, std::uint32_t& width, std::uint32_t& height,
                           const std::string& help);

// Sets `target` when the option is given, leaving it empty otherwise.
template <class T>
CLI::Option* addOptional(CLI::App& app, const std::string& name, std::optional<T>& target, const std::string& help) {
    return app.add_option_function<T>(name, [&target](const T& v) { target = v; }, help);
}

// An option whose value is one of the names in `choices` (a wrong one is refused with the
// list of names); calls set with the value beside the name given.
template <class T, class Set>
CLI::Option* addChoice(CLI::App& app, const std::string& name, std::vector<std::pair<std::string, T>> choices,
                       Set set, const std::string& help) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    return app
        .add_option_function<std::string>(
            name,
            [choices = std::move(choices), set](const std::string& given) {
                for (const auto& [n, value] : choices)
                    if (n == given) set(value);
            },
            help)
        ->check(CLI::IsMember(names));
}

} // namespace rtgi::cli
