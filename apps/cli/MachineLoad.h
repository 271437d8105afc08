#pragma once
// The machine's load, for the programs whose reports are committed (rtgi-bench
// --thesis-table --write, a full rtgi-tradeoff run): a timing taken while something else
// runs can be twice the quiet one, so such a run refuses to start on a busy machine, as
// benchmark tools warn about CPU scaling, unless its user says they know why.
//
//     bool allowLoad = false;
//     app.add_flag("--allow-load", allowLoad, rtgi::cli::kAllowLoadHelp);
//     ...
//     if (auto why = rtgi::cli::busyMachine(allowLoad)) { std::fprintf(stderr, "%s\n", why->c_str()); return 1; }
//     report << "load average at start: " << rtgi::cli::loadAverageText();
#include <optional>
#include <string>

namespace rtgi::cli {

// Above this one-minute load average a report's timings are not quiet ones; the
// environment's RTGI_QUIET_LOAD replaces it (a machine whose idle load differs; the tests
// set it below zero to see the refusal).
constexpr double kQuietLoad = 0.5;
double quietLoad();
constexpr const char* kAllowLoadHelp =
    "start even when the one-minute load average is above 0.5 ($RTGI_QUIET_LOAD); its timings will not be quiet ones";

// "0.31 0.80 1.02": the 1, 5 and 15 minute load averages ("unknown" without /proc/loadavg).
std::string loadAverageText();
// The one-minute load average; nullopt where the system does not say.
std::optional<double> oneMinuteLoad();

// Why a report run must not start now ("the one-minute load average is 1.32, above 0.5:
// ... or pass --allow-load"), or nullopt when the machine is quiet or allowLoad is set.
std::optional<std::string> busyMachine(bool allowLoad);

} // namespace rtgi::cli
