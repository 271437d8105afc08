#pragma once
// A 128-bit content hash for cache keys (not cryptographic).
//
// The reference cache (ReferenceCache.h) names a file after the hash of everything that
// decides its contents: scene geometry, G-buffer samples, radius and sampling options.
// 128 bits make an accidental collision between two real inputs negligible; nobody is
// expected to forge cache files, so speed matters more than resistance to attack.
//
//     rtgi::reference::Hasher h;
//     h.bytes(positions.data(), positions.size_bytes());
//     h.value(radius);
//     std::string name = h.finish().hex();   // 32 hex digits
#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

namespace rtgi::reference {

struct Hash128 {
    std::uint64_t lo = 0, hi = 0;
    std::string hex() const; // 32 lowercase hex digits, hi first
    friend bool operator==(const Hash128&, const Hash128&) = default;
};

class Hasher {
public:
    void bytes(const void* data, std::size_t size);
    // Hashes the object representation of a trivially copyable value (no padding in the
    // types used here: integers, floats, glm vectors).
    template <typename T>
    void value(const T& v) {
        static_assert(std::is_trivially_copyable_v<T>);
        bytes(&v, sizeof v);
    }
    Hash128 finish() const;

private:
    void word(std::uint64_t w);
    // Two lanes with different multipliers; each is a multiply-rotate chain over 8-byte
    // words, finished with a full avalanche so nearby inputs give unrelated keys.
    std::uint64_t a_ = 0x243f6a8885a308d3ull, b_ = 0x13198a2e03707344ull;
    std::uint64_t length_ = 0;
    std::uint64_t pending_ = 0; // bytes not yet forming a full word
    unsigned pendingCount_ = 0;
};

// splitmix64's finaliser: a bijective 64-bit mixer with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    x ^= x >> 31;
    return x;
}

} // namespace rtgi::reference
