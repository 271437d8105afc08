#include "LoggedErrorCheck.h"

#include <algorithm>

namespace rtgi::test {
namespace {

LoggedErrorCheck* activeCheck = nullptr;

} // namespace

LoggedErrorCheck::LoggedErrorCheck() {
    activeCheck = this;
    observer_ = std::make_unique<ScopedLogObserver>(
        [this](LogLevel level, std::string_view message) { observe(level, message); });
}

LoggedErrorCheck::~LoggedErrorCheck() {
    observer_.reset();
    if (activeCheck == this) activeCheck = nullptr;
}

LoggedErrorCheck* LoggedErrorCheck::active() { return activeCheck; }

void LoggedErrorCheck::observe(LogLevel level, std::string_view message) {
    if (level != LogLevel::Error) return;
    std::lock_guard lock(mutex_);
    // The innermost expectation first: the one the test declared closest to the call.
    for (auto it = expectations_.rbegin(); it != expectations_.rend(); ++it)
        if ((*it)->accepts(message)) return;
    unexpected_.emplace_back(message);
}

void LoggedErrorCheck::report(std::string_view when) {
    std::vector<std::string> lines;
    {
        std::lock_guard lock(mutex_);
        lines.swap(unexpected_);
    }
    if (lines.empty()) return;
    std::string text = std::to_string(lines.size()) + " error line(s) logged " + std::string(when) +
                       " (declare an error provoked on purpose with ExpectLoggedErrors):";
    for (const std::string& line : lines) text += "\n  " + line;
    ADD_FAILURE() << text;
}

ExpectLoggedErrors::ExpectLoggedErrors(std::initializer_list<std::string> fragments)
    : fragments_(fragments), seen_(fragments_.size(), 0), check_(LoggedErrorCheck::active()) {
    if (!check_) {
        ADD_FAILURE() << "ExpectLoggedErrors without a LoggedErrorCheck: make this test binary with "
                         "rtgi_add_gtest(... CHECK_LOGGED_ERRORS)";
        return;
    }
    std::lock_guard lock(check_->mutex_);
    check_->expectations_.push_back(this);
}

ExpectLoggedErrors::~ExpectLoggedErrors() {
    if (!check_) return;
    std::vector<std::string> missing;
    {
        std::lock_guard lock(check_->mutex_);
        std::erase(check_->expectations_, this);
        for (std::size_t i = 0; i < fragments_.size(); ++i)
            if (seen_[i] == 0) missing.push_back(fragments_[i]);
    }
    for (const std::string& fragment : missing)
        ADD_FAILURE() << "expected an error line containing \"" << fragment << "\"; none was logged";
}

bool ExpectLoggedErrors::accepts(std::string_view line) {
    for (std::size_t i = 0; i < fragments_.size(); ++i)
        if (line.find(fragments_[i]) != std::string_view::npos) {
            ++seen_[i];
            return true;
        }
    return false;
}

void LoggedErrorListener::OnTestStart(const ::testing::TestInfo&) {
    check_.report("before this test began (static set-up or SetUpTestSuite)");
}

void LoggedErrorListener::OnTestEnd(const ::testing::TestInfo&) { check_.report("during this test"); }

void LoggedErrorListener::OnTestSuiteEnd(const ::testing::TestSuite&) {
    check_.report("after the suite's last test (TearDownTestSuite)");
}

} // namespace rtgi::test
