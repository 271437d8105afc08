#include "model/detail/Text.h"

namespace rtgi::detail {

namespace {
void appendUtf8(std::string& s, std::uint32_t cp) {
    if (cp < 0x80) s += char(cp);
    else if (cp < 0x800) { s += char(0xC0 | (cp >> 6)); s += char(0x80 | (cp & 0x3F)); }
    else if (cp < 0x10000) {
        s += char(0xE0 | (cp >> 12)); s += char(0x80 | ((cp >> 6) & 0x3F)); s += char(0x80 | (cp & 0x3F));
    } else {
        s += char(0xF0 | (cp >> 18)); s += char(0x80 | ((cp >> 12) & 0x3F));
        s += char(0x80 | ((cp >> 6) & 0x3F)); s += char(0x80 | (cp & 0x3F));
    }
}
} // namespace

std::string_view decodeText(std::span<const std::byte> bytes, std::string& storage) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    std::size_t n = bytes.size();
    if (n >= 3 && b[0] == 0xEF && b[1] == 0xBB && b[2] == 0xBF)
        return std::string_view(reinterpret_cast<const char*>(b + 3), n - 3);
    if (n >= 2 && ((b[0] == 0xFF && b[1] == 0xFE) || (b[0] == 0xFE && b[1] == 0xFF))) {
        bool be = b[0] == 0xFE;
        storage.clear();
        storage.reserve(n / 2);
        for (std::size_t i = 2; i + 1 < n; i += 2) {
            std::uint32_t u = be ? (b[i] << 8 | b[i + 1]) : (b[i + 1] << 8 | b[i]);
            if (u >= 0xD800 && u < 0xDC00 && i + 3 < n) {
                std::uint32_t l = be ? (b[i + 2] << 8 | b[i + 3]) : (b[i + 3] << 8 | b[i + 2]);
                if (l >= 0xDC00 && l < 0xE000) {
                    u = 0x10000 + ((u - 0xD800) << 10) + (l - 0xDC00);
                    i += 2;
                }
            }
            appendUtf8(storage, u);
        }
        return storage;
    }
    return std::string_view(reinterpret_cast<const char*>(b), n);
}

} // namespace rtgi::detail
