// The plot reads on its own: its title, axis labels, each series' legend name and each
// reference line's label are drawn, inside the image, and inked (pixels that are not the
// white background inside each one's box); the series keep their colours.
#include <gtest/gtest.h>

#include <set>

#include "Plot.h"
#include "core/CResourceManager.h"

namespace rtgi::tradeoff {
namespace {

PlotSpec spec() {
    PlotSpec s;
    s.title = "AO error against GPU time";
    s.xLabel = "GPU time a frame (ms, log scale)";
    s.yLabel = "PSNR sRGB (dB)";
    s.series = {"ssao", "haao-far"};
    s.lines = {{24.0, "screen-space limit, best T"}, {18.0, "screen-space limit, T = inf"}};
    s.font = CResourceManager().resolve(ResourceKind::Font, "DejaVuSans.ttf");
    return s;
}

int inkIn(const PlotImage& img, const PlotText& t) {
    int ink = 0;
    for (int y = t.y; y < t.y + t.height; ++y)
        for (int x = t.x; x < t.x + t.width; ++x) {
            const std::uint8_t* p = &img.rgb[(std::size_t(y) * std::size_t(img.width) + std::size_t(x)) * 3];
            ink += p[0] < 200 || p[1] < 200 || p[2] < 200;
        }
    return ink;
}

TEST(TradeoffPlot, EveryLabelIsDrawnAndInked) {
    const std::vector<PlotPoint> points = {{2.0, 20.0, 0, true}, {5.0, 22.0, 0, true}, {3.0, 19.0, 1, false}, {40.0, 23.0, 1, true}};
    const PlotSpec s = spec();
    const PlotImage img = drawScatter(points, s);
    ASSERT_EQ(img.rgb.size(), std::size_t(img.width) * std::size_t(img.height) * 3);
    std::set<std::string> wanted = {s.title, s.xLabel, s.yLabel, "ssao", "haao-far", "Pareto front", "screen-space limit",
                                    s.lines[0].label, s.lines[1].label};
    for (const PlotText& t : img.texts) {
        ASSERT_GE(t.x, 0) << t.text;
        ASSERT_GE(t.y, 0) << t.text;
        ASSERT_LE(t.x + t.width, img.width) << t.text;
        ASSERT_LE(t.y + t.height, img.height) << t.text;
        if (!t.text.empty()) {
            EXPECT_GT(inkIn(img, t), 4 * int(t.text.size())) << t.text;
        }
        wanted.erase(t.text);
    }
    for (const std::string& w : wanted) ADD_FAILURE() << "not drawn: " << w;
}

TEST(TradeoffPlot, SeriesKeepTheirColours) {
    const std::vector<PlotPoint> points = {{2.0, 20.0, 0, false}, {30.0, 25.0, 1, false}};
    const PlotImage img = drawScatter(points, spec());
    for (std::size_t series = 0; series < 2; ++series) {
        int n = 0;
        for (std::size_t i = 0; i < img.rgb.size(); i += 3)
            n += img.rgb[i] == kSeriesColours[series][0] && img.rgb[i + 1] == kSeriesColours[series][1] &&
                 img.rgb[i + 2] == kSeriesColours[series][2];
        EXPECT_GE(n, 25) << "series " << series;   // its point (5 x 5) and its legend swatch
    }
}

TEST(TradeoffPlot, MissingFontIsAnErrorNamingIt) {
    PlotSpec s = spec();
    s.font = "/nonexistent/font.ttf";
    try {
        drawScatter({}, s);
        FAIL() << "no error";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace rtgi::tradeoff
