#pragma once
// Bounds-checked little-endian reads for the binary loaders. Every read checks the bytes
// that remain (64-bit arithmetic) and throws rtgi::Error naming the file and the byte
// offset, so a parser cannot read past its buffer whatever the counts in the file say.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>

#include "core/Error.h"

namespace rtgi::detail {

class ByteReader {
public:
    ByteReader(std::span<const std::byte> data, const std::string& name)
        : data_(data), name_(name) {}

    std::uint64_t size() const { return data_.size(); }
    std::uint64_t remaining(std::uint64_t at) const { return at <= data_.size() ? data_.size() - at : 0; }
    const std::string& name() const { return name_; }

    [[noreturn]] void fail(std::uint64_t at, const std::string& what) const {
        throw Error(where(name_, at), what);
    }
    void need(std::uint64_t at, std::uint64_t bytes, const char* what) const {
        if (at > data_.size() || bytes > data_.size() - at) truncated(at, bytes, what);
    }
    std::uint8_t u8(std::uint64_t at) const { need(at, 1, "byte"); return std::uint8_t(data_[at]); }
    std::uint16_t u16(std::uint64_t at) const {
        need(at, 2, "uint16");
        return std::uint16_t(unsigned(data_[at]) | unsigned(data_[at + 1]) << 8);
    }
    std::uint32_t u32(std::uint64_t at) const {
        need(at, 4, "uint32");
        return std::uint32_t(data_[at]) | std::uint32_t(data_[at + 1]) << 8 |
               std::uint32_t(data_[at + 2]) << 16 | std::uint32_t(data_[at + 3]) << 24;
    }
    std::int16_t i16(std::uint64_t at) const { return std::int16_t(u16(at)); }
    std::int32_t i32(std::uint64_t at) const { return std::int32_t(u32(at)); }
    float f32(std::uint64_t at) const {
        std::uint32_t u = u32(at);
        float f;
        std::memcpy(&f, &u, 4);
        return f;
    }
    // A float that must be finite: NaN and Inf are rejected, not sanitised, because a
    // file that has them is broken and a silent zero would hide that.
    float finite(std::uint64_t at, const char* what) const {
        float f = f32(at);
        if (!std::isfinite(f)) notFinite(at, what);
        return f;
    }
    // `count` records of N finite floats from `at` on, each handed to put(i, values): one
    // bounds check for the run instead of one a value (vertex arrays are most of a 3DS
    // file). The first bad value fails as finite() would.
    template <int N, class Put>
    void finiteRecords(std::uint64_t at, std::uint64_t count, const char* what, Put&& put) const {
        // Callers' counts are 16- or 32-bit fields, so 4 * N * count does not wrap.
        if (count > remaining(at) / (4 * N)) truncated(at, 4 * N * count, what);
        const std::byte* p = data_.data() + at;
        for (std::uint64_t i = 0; i < count; ++i) {
            float v[N];
            for (int k = 0; k < N; ++k, p += 4) {
                const std::uint32_t u = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 |
                                        std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
                std::memcpy(&v[k], &u, 4);
                if (!std::isfinite(v[k])) notFinite(at + 4 * (N * i + std::uint64_t(k)), what);
            }
            put(i, v);
        }
    }
    // A NUL-terminated string that must end before `limit`; a fixed-size field is read
    // with strnlen semantics via fixedString.
    std::string cstring(std::uint64_t at, std::uint64_t limit, std::uint64_t& next) const {
        if (limit > data_.size()) limit = data_.size();
        for (std::uint64_t i = at; i < limit; ++i)
            if (data_[i] == std::byte{0}) {
                next = i + 1;
                return std::string(reinterpret_cast<const char*>(data_.data() + at), i - at);
            }
        fail(at, "string not terminated inside its chunk");
    }
    std::string fixedString(std::uint64_t at, std::uint64_t width) const {
        need(at, width, "name");
        const char* p = reinterpret_cast<const char*>(data_.data() + at);
        return std::string(p, strnlen(p, width));
    }
    const std::byte* ptr(std::uint64_t at) const { return data_.data() + at; }

private:
    // Out of line and cold, so that the checks above inline into the parsers' loops.
    [[noreturn, gnu::cold, gnu::noinline]] void truncated(std::uint64_t at, std::uint64_t bytes, const char* what) const {
        fail(at, std::string("truncated: ") + what + " needs " + std::to_string(bytes) +
                     " bytes, " + std::to_string(remaining(at)) + " left");
    }
    [[noreturn, gnu::cold, gnu::noinline]] void notFinite(std::uint64_t at, const char* what) const {
        fail(at, std::string(what) + " is not a finite number");
    }

    std::span<const std::byte> data_;
    const std::string& name_;
};

} // namespace rtgi::detail
