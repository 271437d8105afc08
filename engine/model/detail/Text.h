#pragma once
// Text helpers shared by the OBJ and MTL parsers: decoding (UTF-8 BOM, UTF-16 with BOM),
// whitespace, and fast number parsing without std::string per token.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rtgi::detail {

// The text of a file as UTF-8: a view of `bytes` (minus a UTF-8 BOM), or of `storage`
// when the file was UTF-16 (BOM FF FE or FE FF) and had to be converted.
std::string_view decodeText(std::span<const std::byte> bytes, std::string& storage);

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline const char* skipSpace(const char* p, const char* e) {
    while (p < e && isSpace(*p)) ++p;
    return p;
}
inline const char* skipToken(const char* p, const char* e) {
    while (p < e && !isSpace(*p)) ++p;
    return p;
}

// Parses one float token. Accepts a leading '+', which std::from_chars does not; the
// rest of the token after a valid number is ignored (real files write "3.1+e2"), so a
// token that does not start with a number is the only failure.
inline bool parseFloat(const char*& p, const char* e, float& out) {
    p = skipSpace(p, e);
    const char* s = p;
    if (s < e && *s == '+') ++s;
    auto r = std::from_chars(s, e, out);
    if (r.ec == std::errc::result_out_of_range) {
        // from_chars leaves `out` untouched on overflow; the token is a number, just a
        // huge or tiny one. Treat as out of range: the caller rejects non-finite.
        out = (*s == '-') ? -HUGE_VALF : HUGE_VALF;
        const char* t = s;
        while (t < e && !isSpace(*t)) ++t;
        // Underflow also reports out_of_range; a value like 1e-50 is effectively 0.
        std::string_view tok(s, std::size_t(t - s));
        auto ep = tok.find_first_of("eE");
        if (ep != std::string_view::npos && ep + 1 < tok.size() && tok[ep + 1] == '-') out = 0.0f;
        p = t;
        return true;
    }
    if (r.ec != std::errc()) return false;
    p = skipToken(r.ptr, e);
    return true;
}

// Parses a signed decimal integer; false when there are no digits or it overflows int64.
inline bool parseInt(const char*& p, const char* e, std::int64_t& out) {
    const char* s = p;
    bool neg = false;
    if (s < e && (*s == '-' || *s == '+')) neg = (*s++ == '-');
    if (s == e || unsigned(*s - '0') > 9) return false;
    std::int64_t v = 0;
    while (s < e && unsigned(*s - '0') <= 9) {
        if (v > (INT64_MAX - 9) / 10) return false;
        v = v * 10 + (*s++ - '0');
    }
    out = neg ? -v : v;
    p = s;
    return true;
}

// The rest of a line with surrounding whitespace trimmed.
inline std::string_view restOfLine(const char* p, const char* e) {
    p = skipSpace(p, e);
    while (e > p && isSpace(e[-1])) --e;
    return std::string_view(p, std::size_t(e - p));
}

} // namespace rtgi::detail
