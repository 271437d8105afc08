#pragma once
// The buffered output every rtgi_export writer goes through: a std::string buffer flushed
// with write(2) whenever it passes a chunk (1 MiB), so memory stays bounded for any model
// and no value passes through an ostream. The hot loops write through a raw cursor into
// space reserved at the buffer's end (Tail), since std::string appends check capacity
// per character.
//
//     RawWriter w(tmpPath);
//     std::string& s = w.buf();
//     s += "header\n";
//     Tail t(s, n * 32);            // room for n records of at most 32 bytes
//     char* d = t.begin();
//     for (...) d = floatAt(d, x);  // or putLE(d, x) for binary
//     t.end(d);
//     w.maybeFlush();
//     w.close();                    // throws rtgi::Error naming the file on a failed write/close
//
// RTGI_CONVERT_SLOW_WRITE (slowWriteRequested, ModelExport.h) makes the chunks 16 KiB with
// a pause after each, so a test can kill the process mid-write.
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <string>

namespace rtgi {

class RawWriter {
public:
    explicit RawWriter(const std::filesystem::path& path);
    ~RawWriter();
    RawWriter(const RawWriter&) = delete;
    RawWriter& operator=(const RawWriter&) = delete;

    std::string& buf() { return buf_; }
    void maybeFlush() { if (buf_.size() >= chunk_) flush(); }
    void flush();
    // Writes `n` bytes from `data` straight to the file after what is buffered (a large
    // block already in its final layout needs no copy into the buffer).
    void writeDirect(const void* data, std::size_t n);
    void close();

private:
    std::filesystem::path path_;
    int fd_ = -1;
    bool slow_ = false;
    std::size_t chunk_;
    std::string buf_;
};

// Space for at most `most` bytes at the end of `str`; end(d) trims to what was written.
struct Tail {
    std::string& s;
    std::size_t base;
    Tail(std::string& str, std::size_t most) : s(str), base(str.size()) { s.resize(base + most); }
    char* begin() { return s.data() + base; }
    void end(char* d) { s.resize(std::size_t(d - s.data())); }
};

// Shortest text that reads back to the same float ("-0" stays "-0"): at most 16 bytes.
inline char* floatAt(char* d, float f) { return std::to_chars(d, d + 32, f).ptr; }
inline char* uintAt(char* d, std::uint64_t v) { return std::to_chars(d, d + 24, v).ptr; }
inline void putFloat(std::string& s, float f) {
    char tmp[32];
    s.append(tmp, floatAt(tmp, f));
}
inline void putUint(std::string& s, std::uint64_t v) {
    char tmp[24];
    s.append(tmp, uintAt(tmp, v));
}

// Little-endian binary values (PLY binary_little_endian, STL).
template <class T>
inline char* putLE(char* d, T v) {
    static_assert(sizeof(T) == 1 || sizeof(T) == 2 || sizeof(T) == 4, "1, 2 or 4 bytes");
    if constexpr (std::endian::native == std::endian::little || sizeof(T) == 1) {
        std::memcpy(d, &v, sizeof(T));
    } else {
        unsigned char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        for (std::size_t i = 0; i < sizeof(T); ++i) d[i] = char(b[sizeof(T) - 1 - i]);
    }
    return d + sizeof(T);
}

} // namespace rtgi
