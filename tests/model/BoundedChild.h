#pragma once
// Runs a piece of a test in a forked child whose address space is capped, so that an
// unbounded allocation fails the test (the child runs out of memory) instead of passing
// slowly on a machine with memory to spare, and a hang ends at an alarm.
//
//     auto r = rtgi::test::runBounded([&] { rtgi::loadModel(p); return std::string("loaded"); });
//     ASSERT_EQ(r.outcome, rtgi::test::Outcome::Error) << r.text;   // r.text: the what()
//
// The cap is kBoundedExtraBytes above what the process maps when it forks (the test
// binary's libraries and heap), so it does not depend on how big the binary is.
// Sanitizer builds cannot run under RLIMIT_AS: ASan and TSan reserve terabytes of shadow
// address space at start and fail any mapping once capped. There the child runs without
// the cap (RLIMIT_AS is left alone) and r.capped says so; the outcome is still checked.
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <exception>
#include <functional>
#include <new>
#include <ostream>
#include <string>

#include <signal.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/Error.h"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define RTGI_TEST_SHADOW_MEMORY 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define RTGI_TEST_SHADOW_MEMORY 1
#endif
#endif

namespace rtgi::test {

// 1 GiB: ten times what any bounded case here needs, far below what an allocation sized
// by a declared count in the billions asks for.
inline constexpr std::size_t kBoundedExtraBytes = std::size_t(1) << 30;
// A guard against a hang, not a timing test: the slowest case here (a million-corner face,
// 37 MB of OBJ) takes about 2 s on an idle 2-core machine, several times that under a
// sanitizer on a loaded one.
inline constexpr unsigned kBoundedSeconds = 120;

enum class Outcome {
    Returned,     // the work returned; text is what it returned
    Error,        // it threw rtgi::Error; text is what()
    OutOfMemory,  // std::bad_alloc: it asked for more than the cap
    OtherThrow,   // another exception; text is what()
    Crashed,      // killed by a signal (text names it), the alarm included
};

inline const char* toString(Outcome o) {
    switch (o) {
    case Outcome::Returned: return "returned";
    case Outcome::Error: return "rtgi::Error";
    case Outcome::OutOfMemory: return "out of memory";
    case Outcome::OtherThrow: return "other exception";
    case Outcome::Crashed: break;
    }
    return "crashed";
}

// For gtest's messages: ASSERT_EQ(r.outcome, Outcome::Error) prints the names.
inline void PrintTo(Outcome o, std::ostream* os) { *os << toString(o); }

struct BoundedResult {
    Outcome outcome = Outcome::Crashed;
    std::string text;
    bool capped = false;  // the address-space cap applied (false in sanitizer builds)
    double seconds = 0;   // the child's wall time
};

// Streams as "rtgi::Error: <text>" for failure messages.
inline std::ostream& operator<<(std::ostream& os, const BoundedResult& r) {
    return os << toString(r.outcome) << ": " << r.text << (r.capped ? "" : " (no address-space cap)");
}

namespace detail {
inline std::size_t mappedBytes() {
    // /proc/self/statm: total program size in pages, first.
    std::FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (f) {
        if (std::fscanf(f, "%lu", &pages) != 1) pages = 0;
        std::fclose(f);
    }
    return std::size_t(pages) * std::size_t(sysconf(_SC_PAGESIZE));
}
inline void writeAll(int fd, const std::string& s) {
    const char* p = s.data();
    std::size_t left = s.size();
    while (left) {
        ssize_t n = ::write(fd, p, left);
        if (n <= 0) return;
        p += n;
        left -= std::size_t(n);
    }
}
} // namespace detail

// Runs work() in a child process under the cap and the alarm; see above.
inline BoundedResult runBounded(const std::function<std::string()>& work, std::size_t extraBytes = kBoundedExtraBytes) {
    BoundedResult r;
#ifndef RTGI_TEST_SHADOW_MEMORY
    r.capped = true;
#endif
    int fds[2];
    if (::pipe(fds) != 0) {
        r.text = "pipe failed";
        return r;
    }
    std::fflush(nullptr);  // nothing buffered is written twice
    const auto start = std::chrono::steady_clock::now();
    const std::size_t cap = detail::mappedBytes() + extraBytes;
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::close(fds[0]);
        if (r.capped) {
            rlimit lim{cap, cap};
            ::setrlimit(RLIMIT_AS, &lim);
        }
        ::alarm(kBoundedSeconds);
        char code = 'C';
        std::string text;
        try {
            text = work();
            code = 'R';
        } catch (const std::bad_alloc& e) {
            code = 'M';
            text = e.what();
        } catch (const Error& e) {
            code = 'E';
            text = e.what();
        } catch (const std::exception& e) {
            code = 'X';
            text = e.what();
        }
        detail::writeAll(fds[1], std::string(1, code) + text);
        ::close(fds[1]);
        ::_exit(0);  // no atexit handlers, no gtest teardown in the child
    }
    ::close(fds[1]);
    if (pid < 0) {
        ::close(fds[0]);
        r.text = "fork failed";
        return r;
    }
    std::string got;
    char buf[4096];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
        if (n < 0) {
            if (errno == EINTR) continue;
            break;
        }
        got.append(buf, std::size_t(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        r.outcome = Outcome::Crashed;
        r.text = std::string("killed by signal ") + std::to_string(sig) + " (" + strsignal(sig) + ")" +
                 (sig == SIGALRM ? ": still running after " + std::to_string(kBoundedSeconds) + " s" : "");
        return r;
    }
    if (got.empty()) {
        r.text = "the child said nothing (exit status " + std::to_string(WEXITSTATUS(status)) + ")";
        return r;
    }
    switch (got[0]) {
    case 'R': r.outcome = Outcome::Returned; break;
    case 'E': r.outcome = Outcome::Error; break;
    case 'M': r.outcome = Outcome::OutOfMemory; break;
    default: r.outcome = Outcome::OtherThrow; break;
    }
    r.text = got.substr(1);
    return r;
}

} // namespace rtgi::test
