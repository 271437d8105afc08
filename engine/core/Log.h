#pragma once
// Engine-wide logging.
//
// Every subsystem reports through rtgi::log(); a backend routes its driver's debug
// messages (KHR_debug on GL) here too, so one sink sees everything. Tests install a
// sink to capture messages, or to turn errors into failures:
//
//     rtgi::ScopedLogSink capture([&](rtgi::LogLevel l, std::string_view m) { ... });
//
// Without a sink, warnings and errors go to stderr and info is dropped unless
// RTGI_LOG=info (or debug) is set in the environment.
//
// An observer sees every message whatever sink is installed, so a test harness can fail
// a test on any error line even when the test captures the log with a sink of its own:
//
//     rtgi::ScopedLogObserver watch([&](rtgi::LogLevel l, std::string_view m) { ... });
#include <functional>
#include <string>
#include <string_view>

namespace rtgi {

enum class LogLevel { Debug, Info, Warning, Error };

using LogSink = std::function<void(LogLevel, std::string_view message)>;

void log(LogLevel level, std::string_view message);
inline void logInfo(std::string_view m) { log(LogLevel::Info, m); }
inline void logWarning(std::string_view m) { log(LogLevel::Warning, m); }
inline void logError(std::string_view m) { log(LogLevel::Error, m); }

std::string_view toString(LogLevel level);

// Installs a sink for its lifetime and restores the previous one afterwards.
class ScopedLogSink {
public:
    explicit ScopedLogSink(LogSink sink);
    ~ScopedLogSink();
    ScopedLogSink(const ScopedLogSink&) = delete;
    ScopedLogSink& operator=(const ScopedLogSink&) = delete;

private:
    LogSink previous_;
};

// Adds an observer for its lifetime. Observers run before the sink, in the order they
// were made, under the log's lock: they must not log themselves.
class ScopedLogObserver {
public:
    explicit ScopedLogObserver(LogSink observer);
    ~ScopedLogObserver();
    ScopedLogObserver(const ScopedLogObserver&) = delete;
    ScopedLogObserver& operator=(const ScopedLogObserver&) = delete;

private:
    LogSink observer_;
};

} // namespace rtgi
