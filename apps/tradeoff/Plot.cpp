#include "Plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace rtgi::tradeoff {
namespace {

// 3x5 glyphs, one row per 3 bits (MSB = left), for "0123456789.-".
constexpr std::uint8_t kGlyphs[12][5] = {
    {7, 5, 5, 5, 7}, {2, 6, 2, 2, 7}, {7, 1, 7, 4, 7}, {7, 1, 7, 1, 7}, {5, 5, 7, 1, 1}, {7, 4, 7, 1, 7},
    {7, 4, 7, 5, 7}, {7, 1, 1, 1, 1}, {7, 5, 7, 5, 7}, {7, 5, 7, 1, 7}, {0, 0, 0, 0, 2}, {0, 0, 7, 0, 0},
};

struct Canvas {
    PlotImage& img;
    void set(int x, int y, std::array<std::uint8_t, 3> c) {
        if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
        std::uint8_t* p = &img.rgb[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 3];
        p[0] = c[0];
        p[1] = c[1];
        p[2] = c[2];
    }
    void line(int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {   // Bresenham
        const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1, dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
        int err = dx + dy;
        for (;;) {
            set(x0, y0, c);
            if (x0 == x1 && y0 == y1) break;
            const int e2 = 2 * err;
            if (e2 >= dy) { err += dy; x0 += sx; }
            if (e2 <= dx) { err += dx; y0 += sy; }
        }
    }
    void square(int x, int y, int r, std::array<std::uint8_t, 3> c) {
        for (int j = -r; j <= r; ++j)
            for (int i = -r; i <= r; ++i) set(x + i, y + j, c);
    }
    void ring(int x, int y, int r, std::array<std::uint8_t, 3> c) {
        for (int a = 0; a < 64; ++a) {
            const double t = a * 6.283185307179586 / 64;
            set(x + int(std::lround(r * std::cos(t))), y + int(std::lround(r * std::sin(t))), c);
        }
    }
    // Text of digits, '.', '-' at scale 2; (x, y) is the top-left corner.
    void text(int x, int y, const std::string& s, std::array<std::uint8_t, 3> c) {
        for (char ch : s) {
            const int g = ch == '.' ? 10 : ch == '-' ? 11 : (ch >= '0' && ch <= '9') ? ch - '0' : -1;
            if (g >= 0)
                for (int r = 0; r < 5; ++r)
                    for (int b = 0; b < 3; ++b)
                        if (kGlyphs[g][r] & (4 >> b)) square(x + 2 * b, y + 2 * r, 0, c), set(x + 2 * b + 1, y + 2 * r, c),
                                                          set(x + 2 * b, y + 2 * r + 1, c), set(x + 2 * b + 1, y + 2 * r + 1, c);
            x += 8;
        }
    }
};

double niceStep(double range, int ticks) {
    const double raw = range / std::max(1, ticks);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (m * mag >= raw) return m * mag;
    return 10 * mag;
}

std::string label(double v, double step) {
    char buf[32];
    std::snprintf(buf, sizeof buf, step >= 1 ? "%.0f" : step >= 0.1 ? "%.1f" : "%.2f", v);
    return buf;
}

} // namespace

PlotImage drawScatter(const std::vector<PlotPoint>& points, int width, int height) {
    PlotImage img{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 3, 255)};
    Canvas c{img};
    const int left = 70, right = 20, top = 20, bottom = 50;
    const int pw = width - left - right, ph = height - top - bottom;
    // x: log10 of milliseconds (the methods span two decades); y: linear dB.
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x <= 0) continue;
        xmin = std::min(xmin, p.x);
        xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y);
        ymax = std::max(ymax, p.y);
    }
    if (xmin > xmax) xmin = 0.1, xmax = 10;
    if (ymin > ymax) ymin = 0, ymax = 1;
    const double lx0 = std::floor(std::log10(xmin) * 2) / 2, lx1 = std::max(lx0 + 0.5, std::ceil(std::log10(xmax) * 2) / 2);
    const double ys = niceStep(std::max(ymax - ymin, 1.0), 8);
    const double y0 = std::floor(ymin / ys) * ys - ys * 0.5, y1 = std::ceil(ymax / ys) * ys + ys * 0.5;
    auto px = [&](double x) { return left + int(std::lround((std::log10(std::max(x, 1e-12)) - lx0) / (lx1 - lx0) * pw)); };
    auto py = [&](double y) { return top + ph - int(std::lround((y - y0) / (y1 - y0) * ph)); };
    const std::array<std::uint8_t, 3> black{0, 0, 0}, grid{225, 225, 225}, grey{90, 90, 90};
    for (int d = int(std::floor(lx0)); d <= int(std::ceil(lx1)); ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            const double x = m * std::pow(10.0, d);
            if (std::log10(x) < lx0 - 1e-9 || std::log10(x) > lx1 + 1e-9) continue;
            c.line(px(x), top, px(x), top + ph, grid);
            c.line(px(x), top + ph, px(x), top + ph + 6, black);
            const std::string s = label(x, x);
            c.text(px(x) - int(s.size()) * 4, top + ph + 10, s, grey);
        }
    for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys) {
        c.line(left, py(y), left + pw, py(y), grid);
        c.line(left - 6, py(y), left, py(y), black);
        const std::string s = label(y, ys);
        c.text(left - 10 - int(s.size()) * 8, py(y) - 5, s, grey);
    }
    c.line(left, top, left, top + ph, black);
    c.line(left, top + ph, left + pw, top + ph, black);
    // Pareto front: sorted by time, joined.
    std::vector<PlotPoint> front;
    for (const auto& p : points)
        if (p.pareto && std::isfinite(p.x) && std::isfinite(p.y)) front.push_back(p);
    std::sort(front.begin(), front.end(), [](const PlotPoint& a, const PlotPoint& b) { return a.x < b.x; });
    for (std::size_t i = 1; i < front.size(); ++i)
        c.line(px(front[i - 1].x), py(front[i - 1].y), px(front[i].x), py(front[i].y), black);
    for (const auto& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        c.square(px(p.x), py(p.y), 2, kSeriesColours[std::size_t(p.series) % kSeriesColours.size()]);
    }
    for (const auto& p : front) c.ring(px(p.x), py(p.y), 6, black);
    return img;
}

} // namespace rtgi::tradeoff
