#pragma once
// A flat open-addressing map from a 96-bit key to a uint32 value, for deduplicating
// vertex triplets while parsing. std::unordered_map allocates a node per entry; this
// keeps keys and values in one array, probes linearly, and grows by doubling at 50 %
// load so probes stay short. No erase: loaders only insert.
#include <cstdint>
#include <vector>

namespace rtgi::detail {

struct Key96 {
    std::uint32_t a, b, c;
    bool operator==(const Key96&) const = default;
};

class FlatHash96 {
public:
    explicit FlatHash96(std::size_t expected = 16) { rehash(capacityFor(expected)); }

    // Returns the value stored for key, or stores `value` and returns it.
    std::uint32_t findOrInsert(const Key96& key, std::uint32_t value) {
        if ((size_ + 1) * 2 > slots_.size()) rehash(slots_.size() * 2);
        std::size_t i = hash(key) & mask_;
        for (;;) {
            Slot& s = slots_[i];
            if (s.value == kEmpty) {
                s.key = key;
                s.value = value;
                ++size_;
                return value;
            }
            if (s.key == key) return s.value;
            i = (i + 1) & mask_;
        }
    }
    std::size_t size() const { return size_; }

private:
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
    struct Slot {
        Key96 key;
        std::uint32_t value;
    };
    static std::size_t capacityFor(std::size_t n) {
        std::size_t c = 16;
        while (c < n * 2) c *= 2;
        return c;
    }
    static std::size_t hash(const Key96& k) {
        // The table masks low bits, and a product's low bits see only the factors' low
        // bits; float keys (normal bits) carry their information high. A full 64-bit
        // finaliser (MurmurHash3's fmix64) spreads every input bit over the result.
        std::uint64_t h = (std::uint64_t(k.a) | std::uint64_t(k.b) << 32) ^
                          (std::uint64_t(k.c) * 0x9E3779B97F4A7C15ull);
        h ^= h >> 33;
        h *= 0xFF51AFD7ED558CCDull;
        h ^= h >> 33;
        h *= 0xC4CEB9FE1A85EC53ull;
        h ^= h >> 33;
        return std::size_t(h);
    }
    void rehash(std::size_t capacity) {
        std::vector<Slot> old;
        old.swap(slots_);
        slots_.assign(capacity, Slot{{0, 0, 0}, kEmpty});
        mask_ = capacity - 1;
        size_ = 0;
        for (const Slot& s : old)
            if (s.value != kEmpty) findOrInsert(s.key, s.value);
    }
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
    std::size_t size_ = 0;
};

} // namespace rtgi::detail
