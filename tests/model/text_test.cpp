// The OBJ/MTL number parsers against std::from_chars (the correctly rounded reference).
#include <gtest/gtest.h>

#include <charconv>
#include <cstring>
#include <random>
#include <string>

#include "model/detail/Text.h"

using namespace rtgi::detail;

namespace {
void expectSame(const std::string& s) {
    float ref = 0.0f;
    const char* b = s.data();
    const char* e = b + s.size();
    auto r = std::from_chars(b, e, ref);
    float got = 0.0f;
    const char* p = b;
    bool ok = parseFloat(p, e, got);
    if (r.ec == std::errc()) {
        ASSERT_TRUE(ok) << s;
        std::uint32_t x, y;
        std::memcpy(&x, &ref, 4);
        std::memcpy(&y, &got, 4);
        EXPECT_EQ(x, y) << s << " ref " << ref << " got " << got;
    }
}
} // namespace

TEST(Text, FastFloatMatchesFromChars) {
    std::mt19937_64 rng(12345);
    const char* fixed[] = {"0", "-0", "0.0", "-0.000", "1", "10.927240", "-0.113490", "1e10", "1e-5", "1E+3",
                           "3.4028234e38", "1.17549435e-38", "16777217", "16777219", "0.1", "0.3",
                           "123456789012345678", "9007199254740993", "1e22", "1e23", "5e-324", "7.", ".5",
                           "1e", "2.5e+", "00012.50", "8388609.5", "0.000000000000000000001"};
    for (const char* f : fixed) expectSame(f);
    for (int i = 0; i < 300000; ++i) {
        std::string s;
        if (rng() & 1) s += '-';
        int intDigits = int(rng() % 10), fracDigits = int(rng() % 12);
        for (int k = 0; k < intDigits; ++k) s += char('0' + rng() % 10);
        if (fracDigits || intDigits == 0) {
            s += '.';
            for (int k = 0; k < std::max(fracDigits, 1); ++k) s += char('0' + rng() % 10);
        }
        if (rng() % 4 == 0) s += "e" + std::to_string(int(rng() % 40) - 20);
        expectSame(s);
    }
    // Exact float midpoints written in decimal (where double rounding would go wrong).
    for (int i = 0; i < 20000; ++i) {
        float f = std::uniform_real_distribution<float>(1.0f, 1e6f)(rng);
        double mid = (double(f) + double(std::nextafter(f, 2e6f))) / 2.0;
        char buf[64];
        auto r = std::to_chars(buf, buf + sizeof buf, mid);
        expectSame(std::string(buf, r.ptr));
    }
}

TEST(Text, FindNewline) {
    std::string s(100, 'x');
    for (std::size_t at = 0; at < s.size(); ++at) {
        std::string t = s;
        t[at] = '\n';
        EXPECT_EQ(findNewline(t.data(), t.data() + t.size()) - t.data(), std::ptrdiff_t(at));
        EXPECT_EQ(findNewline(t.data(), t.data() + at), t.data() + at);
    }
}
