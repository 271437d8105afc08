// The logged-error check that this binary's main installs (LoggedErrorCheck.h) catches
// what it promises: a KHR_debug error from a bad GL call, a GL error the driver's
// glGetError check finds, a line hidden from stderr by a test's own sink; an expected
// error passes and an expected error that never comes fails. The last test runs itself
// as a probe in a child process to show that the listener fails a whole test.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

#include "BuiltinBackends.h"
#include "LoggedErrorCheck.h"
#include "TestData.h"
#include "core/Error.h"
#include "core/Log.h"
#include "gl/GLApi.h"
#include "render/BackendRegistry.h"

namespace rtgi::test {
namespace {

constexpr GLenum kNoSuchCapability = 0xDEAD;

LoggedErrorCheck& check() {
    LoggedErrorCheck* c = LoggedErrorCheck::active();
    if (!c) throw Error("this binary's main installed no LoggedErrorCheck");
    return *c;
}

TEST(LoggedErrorCheck, IsInstalledByThisBinarysMain) { EXPECT_NE(LoggedErrorCheck::active(), nullptr); }

class LoggedErrorCheckGL : public ::testing::Test {
protected:
    void SetUp() override {
        registerBuiltinBackends();
        try {
            backend_ = render::createBackend("gl", {.width = 16, .height = 16});
        } catch (const Error& e) {
            RTGI_SKIP_MISSING() << "GL on EGL unavailable here: " << e.what();
        }
    }
    render::BackendInstance backend_;
};

TEST_F(LoggedErrorCheckGL, ReportsAKhrDebugErrorOfABadGLCall) {
    EXPECT_NONFATAL_FAILURE(
        {
            glEnable(kNoSuchCapability);
            check().report("by the probe");
        },
        "GL debug");
    EXPECT_EQ(glGetError(), GLenum(GL_INVALID_ENUM));
}

// Tests create backends with the default options: glGetError after every driver call.
TEST_F(LoggedErrorCheckGL, ReportsTheGLErrorTheDriverFinds) {
    EXPECT_NONFATAL_FAILURE(
        {
            glEnable(kNoSuchCapability);
            backend_.device->destroyBuffer(backend_.device->createBuffer({.size = 16}));
            check().report("by the probe");
        },
        "RTGI-V-BACKEND-FAILURE: createBuffer: GL_INVALID_ENUM");
    EXPECT_EQ(backend_.device->validation().last(), render::ValidationError::BackendFailure);
}

TEST(LoggedErrorCheck, SeesLinesATestSinkHides) {
    EXPECT_NONFATAL_FAILURE(
        {
            {
                ScopedLogSink quiet([](LogLevel, std::string_view) {});
                logError("probe: hidden from stderr");
            }
            check().report("by the probe");
        },
        "probe: hidden from stderr");
}

TEST(LoggedErrorCheck, WarningsPass) {
    logWarning("probe: a warning is not an error");
    check().report("by the probe");
}

TEST(LoggedErrorCheck, ExpectedErrorPasses) {
    ExpectLoggedErrors expected{"probe: provoked on purpose"};
    logError("probe: provoked on purpose (id 1)");
    logError("probe: provoked on purpose (id 2)");
    check().report("by the probe");
}

TEST(LoggedErrorCheck, ExpectedErrorThatNeverComesFails) {
    EXPECT_NONFATAL_FAILURE({ ExpectLoggedErrors expected{"probe: never logged"}; },
                            "expected an error line containing \"probe: never logged\"");
}

TEST(LoggedErrorCheck, AnExpectationAllowsOnlyItsOwnLines) {
    ExpectLoggedErrors expected{"RTGI-V-HANDLE-STALE"};
    logError("RTGI-V-HANDLE-STALE: probe");
    EXPECT_NONFATAL_FAILURE(
        {
            logError("GL debug (id 1): probe");
            check().report("by the probe");
        },
        "GL debug (id 1): probe");
}

// Runs itself in a child process where, seeing the variable, it is the probe: it logs an
// error line and asserts nothing. The check must fail it there.
TEST(LoggedErrorCheck, FailsATestThatLeavesAnErrorLine) {
    constexpr const char* kProbe = "RTGI_LOGGED_ERROR_PROBE";
    if (std::getenv(kProbe)) {
        logError("probe: left by a test that asserts nothing");
        return;
    }
    const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
    const std::string name = "LoggedErrorCheck.FailsATestThatLeavesAnErrorLine";
    const std::string command = std::string(kProbe) + "=1 '" + self + "' --gtest_filter=" + name + " 2>&1";
    FILE* child = popen(command.c_str(), "r");
    ASSERT_NE(child, nullptr) << command;
    std::string output;
    std::array<char, 4096> chunk;
    while (std::size_t n = std::fread(chunk.data(), 1, chunk.size(), child)) output.append(chunk.data(), n);
    const int status = pclose(child);
    ASSERT_TRUE(WIFEXITED(status)) << output;
    EXPECT_EQ(WEXITSTATUS(status), 1) << output;
    EXPECT_NE(output.find("[  FAILED  ] " + name), std::string::npos) << output;
    EXPECT_NE(output.find("probe: left by a test that asserts nothing"), std::string::npos) << output;
}

} // namespace
} // namespace rtgi::test
