#pragma once
// Fails every test that leaves an error line in the engine log: a GL error found by the
// driver's glGetError checks (RTGI-V-BACKEND-FAILURE), a KHR_debug message of type error
// ("GL debug ..."), a validation failure (RTGI-V-...), anything logged at error level;
// even where the test captures the log with a sink of its own (the check observes, see
// core/Log.h). The failure names every line.
//
// Test binaries that render are made with rtgi_add_gtest(... CHECK_LOGGED_ERRORS), whose
// main (LoggedErrorMain.cpp) installs the check around every test. A test that provokes
// an error on purpose says which, by a fragment of the line:
//
//     ExpectLoggedErrors expected{"RTGI-V-HANDLE-STALE"};
//     EXPECT_FALSE(dev().createShaderResourceView({.texture = destroyed}));
//
// While `expected` lives, error lines containing one of its fragments are allowed, and
// each fragment must turn up at least once: a test cannot expect an error that never comes.
#include <gtest/gtest.h>

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "core/Log.h"

namespace rtgi::test {

class ExpectLoggedErrors;

class LoggedErrorCheck {
public:
    LoggedErrorCheck();
    ~LoggedErrorCheck();
    LoggedErrorCheck(const LoggedErrorCheck&) = delete;
    LoggedErrorCheck& operator=(const LoggedErrorCheck&) = delete;

    // The check this process runs under, or null when its main did not install one.
    static LoggedErrorCheck* active();

    // One non-fatal failure naming every unexpected error line since the last report
    // (`when` says when they were logged); nothing when there were none. Clears them.
    void report(std::string_view when);

private:
    friend class ExpectLoggedErrors;
    void observe(LogLevel level, std::string_view message);

    std::mutex mutex_;
    std::vector<std::string> unexpected_;
    std::vector<ExpectLoggedErrors*> expectations_;
    std::unique_ptr<ScopedLogObserver> observer_;   // made last: it writes to the members above
};

class ExpectLoggedErrors {
public:
    ExpectLoggedErrors(std::initializer_list<std::string> fragments);
    ~ExpectLoggedErrors();
    ExpectLoggedErrors(const ExpectLoggedErrors&) = delete;
    ExpectLoggedErrors& operator=(const ExpectLoggedErrors&) = delete;

private:
    friend class LoggedErrorCheck;
    bool accepts(std::string_view line);   // counts the fragment it matched

    std::vector<std::string> fragments_;
    std::vector<std::size_t> seen_;
    LoggedErrorCheck* check_;
};

// Reports through a LoggedErrorCheck at the end of each test, and after a suite for
// what its set-up and tear-down logged. Appended to gtest's listeners by the shared main.
class LoggedErrorListener final : public ::testing::EmptyTestEventListener {
public:
    void OnTestStart(const ::testing::TestInfo&) override;
    void OnTestEnd(const ::testing::TestInfo&) override;
    void OnTestSuiteEnd(const ::testing::TestSuite&) override;

private:
    LoggedErrorCheck check_;
};

} // namespace rtgi::test
