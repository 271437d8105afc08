#pragma once
// Text helpers shared by the OBJ and MTL parsers: decoding (UTF-8 BOM, UTF-16 with BOM),
// whitespace, and fast number parsing without std::string per token.
#include <charconv>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

// The first '\n' in [p, e), or e. Inline 16-byte compares: lines are short, and a libc
// memchr call per line costs more than the scan itself.
inline const char* findNewline(const char* p, const char* e) {
#if defined(__SSE2__)
    const __m128i nl = _mm_set1_epi8('\n');
    while (e - p >= 16) {
        __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
        unsigned m = unsigned(_mm_movemask_epi8(_mm_cmpeq_epi8(v, nl)));
        if (m) return p + __builtin_ctz(m);
        p += 16;
    }
#endif
    while (p < e && *p != '\n') ++p;
    return p;
}

// Correctly rounded fast path for the common "[-]digits[.digits][e[+-]digits]" with at
// most 19 significant digits and a small exponent: the decimal is w * 10^k with w < 2^53
// and |k| <= 22, so one double multiply or divide of exact operands gives the correctly
// rounded double d. Rounding d to float is then correct too unless d sits exactly on a
// midpoint between two floats (the only place double rounding can go wrong); those, and
// everything else (inf, nan, long mantissas, big exponents), return false for
// std::from_chars to handle. On success *end is just past the number.
inline bool fastFloat(const char* p, const char* e, float& out, const char*& end) {
    bool neg = false;
    if (p < e && *p == '-') { neg = true; ++p; }
    std::uint64_t w = 0;
    int digits = 0, scale = 0;
    bool any = false;
    while (p < e && unsigned(*p - '0') <= 9) {
        if (w || *p != '0') { if (++digits > 19) return false; w = w * 10 + unsigned(*p - '0'); }
        ++p;
        any = true;
    }
    if (p < e && *p == '.') {
        ++p;
        while (p < e && unsigned(*p - '0') <= 9) {
            if (w || *p != '0') { if (++digits > 19) return false; w = w * 10 + unsigned(*p - '0'); }
            --scale;
            ++p;
            any = true;
        }
    }
    if (!any) return false;
    if (p < e && (*p == 'e' || *p == 'E')) {
        const char* q = p + 1;
        bool eneg = false;
        if (q < e && (*q == '-' || *q == '+')) eneg = (*q++ == '-');
        if (q < e && unsigned(*q - '0') <= 9) {
            int x = 0;
            while (q < e && unsigned(*q - '0') <= 9) {
                if (x > 1000) return false;
                x = x * 10 + (*q++ - '0');
            }
            scale += eneg ? -x : x;
            p = q;
        }  // else: "1e" is the number 1 followed by junk, as from_chars reads it
    }
    if (w > (std::uint64_t(1) << 53)) return false;
    double d = double(w);
    if (w != 0) {
        static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9, 1e10, 1e11,
                                            1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
        if (scale < -22 || scale > 22) return false;
        d = scale < 0 ? d / kPow10[-scale] : d * kPow10[scale];
        std::uint64_t bits;
        std::memcpy(&bits, &d, 8);
        // A float has 24 significant bits, a double 53: a midpoint has bit 28 set and
        // bits 0..27 clear. (Doubles below float's normal range are handled by from_chars.)
        if ((bits & 0x1FFFFFFFull) == 0x10000000ull || d < 1.2e-38 || d > 3.4e38) return false;
    }
    out = float(neg ? -d : d);
    end = p;
    return true;
}

// Parses one float token. Accepts a leading '+', which std::from_chars does not; the
// rest of the token after a valid number is ignored (real files write "3.1+e2"), so a
// token that does not start with a number is the only failure.
inline bool parseFloat(const char*& p, const char* e, float& out) {
    p = skipSpace(p, e);
    const char* s = p;
    if (s < e && *s == '+') ++s;
    if (const char* f; fastFloat(s, e, out, f)) {
        p = skipToken(f, e);
        return true;
    }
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
