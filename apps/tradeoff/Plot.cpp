#include "Plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "TextRaster.h"

namespace rtgi::tradeoff {
namespace {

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
    void dashed(int x0, int x1, int y, std::array<std::uint8_t, 3> c) {
        for (int x = x0; x <= x1; ++x)
            if ((x / 6) % 2 == 0) set(x, y, c), set(x, y + 1, c);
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

PlotImage drawScatter(const std::vector<PlotPoint>& points, const PlotSpec& spec, int width, int height) {
    PlotImage img{width, height, std::vector<std::uint8_t>(std::size_t(width) * std::size_t(height) * 3, 255), {}};
    Canvas c{img};
    const TextRaster small(spec.font, 12), medium(spec.font, 14), large(spec.font, 17);
    const std::array<std::uint8_t, 3> black{0, 0, 0}, grid{225, 225, 225}, grey{90, 90, 90}, limitColour{120, 120, 120};
    auto text = [&](const TextRaster& f, int x, int y, const std::string& s, std::array<std::uint8_t, 3> colour,
                    TextRaster::Direction d = TextRaster::Right) {
        const int w = f.draw(img.rgb, width, height, x, y, s, colour, d);
        if (d == TextRaster::Right) img.texts.push_back({s, x, y, w, f.lineHeight()});
        else img.texts.push_back({s, x, y, f.lineHeight(), w});
        return w;
    };
    const std::string frontName = "Pareto front", limitName = "screen-space limit";
    int legendWidth = std::max(medium.measure(frontName), spec.lines.empty() ? 0 : medium.measure(limitName));
    for (const std::string& s : spec.series) legendWidth = std::max(legendWidth, medium.measure(s));
    const int left = 90, right = legendWidth + 60, top = 50, bottom = 64;
    const int pw = width - left - right, ph = height - top - bottom;
    // x: log10 of milliseconds (the methods span two decades); y: linear dB, the lines included.
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
    for (const auto& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x <= 0) continue;
        xmin = std::min(xmin, p.x);
        xmax = std::max(xmax, p.x);
        ymin = std::min(ymin, p.y);
        ymax = std::max(ymax, p.y);
    }
    for (const PlotLine& l : spec.lines)
        if (std::isfinite(l.y)) ymin = std::min(ymin, l.y), ymax = std::max(ymax, l.y);
    if (xmin > xmax) xmin = 0.1, xmax = 10;
    if (ymin > ymax) ymin = 0, ymax = 1;
    const double lx0 = std::floor(std::log10(xmin) * 2) / 2, lx1 = std::max(lx0 + 0.5, std::ceil(std::log10(xmax) * 2) / 2);
    const double ys = niceStep(std::max(ymax - ymin, 1.0), 8);
    const double y0 = std::floor(ymin / ys) * ys - ys * 0.5, y1 = std::ceil(ymax / ys) * ys + ys * 0.5;
    auto px = [&](double x) { return left + int(std::lround((std::log10(std::max(x, 1e-12)) - lx0) / (lx1 - lx0) * pw)); };
    auto py = [&](double y) { return top + ph - int(std::lround((y - y0) / (y1 - y0) * ph)); };
    for (int d = int(std::floor(lx0)); d <= int(std::ceil(lx1)); ++d)
        for (double m : {1.0, 2.0, 5.0}) {
            const double x = m * std::pow(10.0, d);
            if (std::log10(x) < lx0 - 1e-9 || std::log10(x) > lx1 + 1e-9) continue;
            c.line(px(x), top, px(x), top + ph, grid);
            c.line(px(x), top + ph, px(x), top + ph + 6, black);
            const std::string s = label(x, x);
            text(small, px(x) - small.measure(s) / 2, top + ph + 8, s, grey);
        }
    for (double y = std::ceil(y0 / ys) * ys; y <= y1 + 1e-9; y += ys) {
        c.line(left, py(y), left + pw, py(y), grid);
        c.line(left - 6, py(y), left, py(y), black);
        const std::string s = label(y, ys);
        text(small, left - 10 - small.measure(s), py(y) - small.lineHeight() / 2, s, grey);
    }
    c.line(left, top, left, top + ph, black);
    c.line(left, top + ph, left + pw, top + ph, black);
    text(large, left + (pw - large.measure(spec.title)) / 2, 12, spec.title, black);
    text(medium, left + (pw - medium.measure(spec.xLabel)) / 2, top + ph + 32, spec.xLabel, black);
    text(medium, 12, top + (ph - medium.measure(spec.yLabel)) / 2, spec.yLabel, black, TextRaster::Up);
    // Reference lines, labelled at their left end just above the line.
    for (const PlotLine& l : spec.lines) {
        if (!std::isfinite(l.y)) continue;
        c.dashed(left, left + pw, py(l.y), limitColour);
        text(small, left + 8, py(l.y) - small.lineHeight() - 1, l.label, grey);
    }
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
    // Legend: a swatch and the name of each series, then the front's and the lines' marks.
    int ly = top + 4;
    const int lx = left + pw + 20;
    for (std::size_t i = 0; i < spec.series.size(); ++i, ly += medium.lineHeight() + 4) {
        c.square(lx + 5, ly + medium.lineHeight() / 2, 4, kSeriesColours[i % kSeriesColours.size()]);
        text(medium, lx + 16, ly, spec.series[i], black);
    }
    ly += 6;
    c.ring(lx + 5, ly + medium.lineHeight() / 2, 6, black);
    text(medium, lx + 16, ly, frontName, black);
    ly += medium.lineHeight() + 4;
    if (!spec.lines.empty()) {
        c.dashed(lx, lx + 12, ly + medium.lineHeight() / 2, limitColour);
        text(medium, lx + 16, ly, limitName, black);
    }
    return img;
}

} // namespace rtgi::tradeoff
