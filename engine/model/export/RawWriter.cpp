#include "model/export/RawWriter.h"

#include <fcntl.h>
#include <unistd.h>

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

void RawWriter::flush() {
    const char* p = buf_.data();
    std::size_t left = buf_.size();
    while (left > 0) {
        ssize_t n = ::write(fd_, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) throw Error(path_.string(), std::string("write failed: ") + std::strerror(errno));
        p += n;
        left -= std::size_t(n);
    }
    buf_.clear();
    if (slow_) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

void RawWriter::close() {
    flush();
    int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw Error(path_.string(), std::string("close failed: ") + std::strerror(errno));
}

} // namespace rtgi
