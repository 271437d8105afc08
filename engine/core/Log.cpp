#include "core/Log.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

namespace rtgi {
namespace {

// Never destroyed: a sink or observer owned by another static (a test harness's listener,
// deleted with gtest's UnitTest at exit) may unregister after this file's statics would
// have gone, in whatever order exit runs destructors. (Reachable to the end, so not a leak.)
std::mutex& sinkMutex() { static auto* m = new std::mutex; return *m; }
LogSink& currentSink() { static auto* s = new LogSink; return *s; }
std::vector<const LogSink*>& observers() { static auto* o = new std::vector<const LogSink*>; return *o; }

LogLevel thresholdFromEnvironment() {
    const char* v = std::getenv("RTGI_LOG");
    if (!v) return LogLevel::Warning;
    if (!std::strcmp(v, "debug")) return LogLevel::Debug;
    if (!std::strcmp(v, "info")) return LogLevel::Info;
    if (!std::strcmp(v, "error")) return LogLevel::Error;
    return LogLevel::Warning;
}

} // namespace

std::string_view toString(LogLevel level) {
    switch (level) {
    case LogLevel::Debug: return "debug";
    case LogLevel::Info: return "info";
    case LogLevel::Warning: return "warning";
    case LogLevel::Error: return "error";
    }
    return "?";
}

void log(LogLevel level, std::string_view message) {
    std::lock_guard lock(sinkMutex());
    for (const LogSink* observer : observers()) (*observer)(level, message);
    if (currentSink()) {
        currentSink()(level, message);
        return;
    }
    static const LogLevel threshold = thresholdFromEnvironment();
    if (level < threshold) return;
    std::fprintf(stderr, "rtgi %.*s: %.*s\n", int(toString(level).size()), toString(level).data(),
                 int(message.size()), message.data());
}

ScopedLogSink::ScopedLogSink(LogSink sink) {
    std::lock_guard lock(sinkMutex());
    previous_ = std::move(currentSink());
    currentSink() = std::move(sink);
}

ScopedLogSink::~ScopedLogSink() {
    std::lock_guard lock(sinkMutex());
    currentSink() = std::move(previous_);
}

ScopedLogObserver::ScopedLogObserver(LogSink observer) : observer_(std::move(observer)) {
    std::lock_guard lock(sinkMutex());
    observers().push_back(&observer_);
}

ScopedLogObserver::~ScopedLogObserver() {
    std::lock_guard lock(sinkMutex());
    std::erase(observers(), &observer_);
}

} // namespace rtgi
