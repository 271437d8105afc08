#include "reference/Hash.h"

#include <cstring>

namespace rtgi::reference {
namespace {
constexpr std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
} // namespace

std::string Hash128::hex() const {
    static const char digits[] = "0123456789abcdef";
    std::string s(32, '0');
    for (int i = 0; i < 16; ++i) {
        s[std::size_t(i)] = digits[(hi >> (60 - 4 * i)) & 15u];
        s[std::size_t(16 + i)] = digits[(lo >> (60 - 4 * i)) & 15u];
    }
    return s;
}

void Hasher::word(std::uint64_t w) {
    a_ = rotl((a_ ^ w) * 0x9e3779b97f4a7c15ull, 29);
    b_ = rotl((b_ + w) * 0xc2b2ae3d27d4eb4full, 31) ^ a_;
}

void Hasher::bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    length_ += size;
    // Finish a partial word first so the result does not depend on how input was split.
    while (size > 0 && pendingCount_ != 0) {
        pending_ |= std::uint64_t(*p++) << (8 * pendingCount_);
        --size;
        if (++pendingCount_ == 8) {
            word(pending_);
            pending_ = 0;
            pendingCount_ = 0;
        }
    }
    for (; size >= 8; size -= 8, p += 8) {
        std::uint64_t w;
        std::memcpy(&w, p, 8);
        word(w);
    }
    for (; size > 0; --size) pending_ |= std::uint64_t(*p++) << (8 * pendingCount_++);
}

Hash128 Hasher::finish() const {
    Hasher h = *this;
    if (h.pendingCount_) h.word(h.pending_ ^ (std::uint64_t(h.pendingCount_) << 56));
    h.word(h.length_);
    return {mix64(h.a_ ^ mix64(h.b_)), mix64(h.b_ + 0x632be59bd9b4e019ull) ^ h.a_};
}

} // namespace rtgi::reference
