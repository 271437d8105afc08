#include "model/export/RawWriter.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <thread>

#include "core/Error.h"
#include "model/export/ModelExport.h"

namespace rtgi {

RawWriter::RawWriter(const std::filesystem::path& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0) throw Error(path.string(), std::string("cannot create: ") + std::strerror(errno));
    slow_ = slowWriteRequested();
    chunk_ = slow_ ? (16u << 10) : (1u << 20);
    buf_.reserve(chunk_ + 4096);
}

RawWriter::~RawWriter() {
    if (fd_ >= 0) ::close(fd_);
}

namespace {
void writeAll(int fd, const std::filesystem::path& path, const char* p, std::size_t left) {
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(path.string(), std::string("write failed: ") + std::strerror(errno));
        p += n;
        left -= std::size_t(n);
    }
}
} // namespace

void RawWriter::flush() {
    writeAll(fd_, path_, buf_.data(), buf_.size());
    buf_.clear();
    if (slow_) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

void RawWriter::writeDirect(const void* data, std::size_t n) {
    if (slow_) {  // keep the test hook's small chunks and pauses
        const char* p = static_cast<const char*>(data);
        for (std::size_t at = 0; at < n; at += chunk_) {
            buf_.append(p + at, std::min(chunk_, n - at));
            flush();
        }
        return;
    }
    flush();
    writeAll(fd_, path_, static_cast<const char*>(data), n);
}

void RawWriter::close() {
    flush();
    int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw Error(path_.string(), std::string("close failed: ") + std::strerror(errno));
}

} // namespace rtgi
