#include "model/export/AtomicOutput.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstring>
#include <mutex>
#include <string>

#include "core/Error.h"

namespace rtgi {
namespace {

// Temporaries the signal handler unlinks: fixed storage, since a handler may neither
// allocate nor lock. A slot is live while its flag is set.
constexpr int kSlots = 4096;
constexpr std::size_t kPathMax = 4096;
char gPaths[kSlots][kPathMax];
std::atomic<bool> gLive[kSlots];
std::mutex gSlotMutex;
std::once_flag gHandlersInstalled;

void onFatalSignal(int sig) {
    for (int i = 0; i < kSlots; ++i)
        if (gLive[i].load(std::memory_order_acquire)) ::unlink(gPaths[i]);
    ::signal(sig, SIG_DFL);
    ::raise(sig);
}

void installHandlers() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) {
        struct sigaction old {};
        ::sigaction(sig, nullptr, &old);
        if (old.sa_handler == SIG_IGN) continue;  // nohup and friends: keep ignoring
        struct sigaction sa {};
        sa.sa_handler = onFatalSignal;
        sigemptyset(&sa.sa_mask);
        ::sigaction(sig, &sa, nullptr);
    }
}

int claimSlot(const std::string& path) {
    if (path.size() >= kPathMax) return -1;
    std::lock_guard lock(gSlotMutex);
    for (int i = 0; i < kSlots; ++i)
        if (!gLive[i].load(std::memory_order_relaxed)) {
            std::memcpy(gPaths[i], path.c_str(), path.size() + 1);
            gLive[i].store(true, std::memory_order_release);
            return i;
        }
    return -1;  // more than kSlots files at once: still removed by the destructor
}

void releaseSlot(int i) {
    if (i >= 0) gLive[i].store(false, std::memory_order_release);
}

} // namespace

AtomicOutput::AtomicOutput() { std::call_once(gHandlersInstalled, installHandlers); }

AtomicOutput::~AtomicOutput() {
    if (committed_) return;
    for (std::size_t i = 0; i < temps_.size(); ++i) {
        std::error_code ec;
        std::filesystem::remove(temps_[i], ec);
        releaseSlot(slots_[i]);
    }
}

std::filesystem::path AtomicOutput::temporaryFor(const std::filesystem::path& finalPath, long pid) {
    std::filesystem::path tmp = finalPath;
    tmp.replace_filename("." + finalPath.stem().string() + ".tmp-" + std::to_string(pid) +
                         finalPath.extension().string());
    return tmp;
}

std::filesystem::path AtomicOutput::add(const std::filesystem::path& finalPath) {
    auto tmp = temporaryFor(finalPath, long(::getpid()));
    for (const auto& t : temps_)
        if (t == tmp) throw Error(finalPath.string(), "the same output file is named twice");
    finals_.push_back(finalPath);
    temps_.push_back(tmp);
    slots_.push_back(claimSlot(tmp.string()));
    return tmp;
}

void AtomicOutput::commit(bool sync) {
    // Data first, names second: after a power cut a renamed file is never empty.
    for (const auto& t : temps_) {
        if (!sync) break;
        int fd = ::open(t.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw Error(t.string(), "temporary output is missing");
        const bool ok = ::fsync(fd) == 0 || errno == EINVAL;  // EINVAL: a FS without fsync
        ::close(fd);
        if (!ok) throw Error(t.string(), std::string("cannot flush to disk: ") + std::strerror(errno));
    }
    for (std::size_t i = 0; i < temps_.size(); ++i) {
        std::error_code ec;
        std::filesystem::rename(temps_[i], finals_[i], ec);
        if (ec) throw Error(finals_[i].string(), "cannot move the written file into place: " + ec.message());
        releaseSlot(slots_[i]);
        slots_[i] = -1;
    }
    committed_ = true;
}

} // namespace rtgi
