// The whole sweep on the three small Cornell-box views (two fitting, one test): the files
// exist and are well formed, the fit saw only the fitting views, the tables report the
// test view, the limit columns and min/median/max times are there, the plot drew its labels;
// and a second run compared with the first (--baseline) finds every measurement unchanged.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "TestData.h"
#include "ViewSet.h"
#include "ao/techniques/TechniqueRegistry.h"

namespace {

TEST(TradeoffSmoke, QuickCornellRunWritesMarkdownJsonAndPng) {
    if (!rtgi::test::sceneFile("cornell-box/CornellBox-Original.obj")) RTGI_SKIP_MISSING() << "no Cornell box in the scenes folder";
    const std::filesystem::path out = rtgi::test::outputDir("tradeoff-smoke");
    std::filesystem::remove_all(out);
    const std::string cmd = "\"" + rtgi::test::tradeoffPath() + "\" --quick --scenes cornell --size 64x64 --max-rays 256 --scenes-dir \"" +
                            rtgi::test::scenesDir().string() + "\" --out \"" + out.string() + "\" 2> \"" + (out.string() + ".log") + "\"";
    const int rc = std::system(cmd.c_str());
    if (rc != 0) {
        std::ifstream log(out.string() + ".log");
        const std::string text((std::istreambuf_iterator<char>(log)), {});
        if (text.find("EGL") != std::string::npos && text.find("backend") != std::string::npos) RTGI_SKIP_MISSING() << text;
        FAIL() << "rtgi-tradeoff failed (" << rc << "):\n" << text;
    }

    std::ifstream js(out / "tradeoff.json");
    ASSERT_TRUE(js.good());
    const nlohmann::json j = nlohmann::json::parse(js);
    ASSERT_TRUE(j.contains("results"));
    ASSERT_FALSE(j["results"].empty());
    const auto& r0 = j["results"][0];
    EXPECT_EQ(r0["scene"], "cornell");
    EXPECT_TRUE(r0["metrics"].contains("psnrSrgbVisibility"));
    EXPECT_TRUE(r0["metrics"].contains("ssim"));
    EXPECT_TRUE(j["fit"]["methods"].contains("ssao"));
    std::set<std::string> methods;
    for (const auto& r : j["results"]) methods.insert(r["method"].get<std::string>());
    EXPECT_EQ(methods.size(), rtgi::ao::techniqueCases().size());

    // The split: views.json says Cornell 0 and 1 fit, 2 tests; the fit saw exactly those two.
    const rtgi::tradeoff::ViewSet set = rtgi::tradeoff::loadViewSet(rtgi::test::sourceDir() / "apps/tradeoff/views.json");
    std::set<int> fitWanted, fitSeen;
    for (const auto& sc : set.scenes)
        if (sc.name == "cornell")
            for (int v = 0; v < int(sc.views.size()); ++v)
                if (sc.views[std::size_t(v)].fit) fitWanted.insert(v);
    ASSERT_FALSE(fitWanted.empty());
    ASSERT_LT(fitWanted.size(), 3u);
    for (const auto& v : j["fit"]["views"]) {
        EXPECT_EQ(v["scene"], "cornell");
        fitSeen.insert(v["view"].get<int>());
    }
    EXPECT_EQ(fitSeen, fitWanted);
    for (const auto& [key, m] : j["fit"]["methods"].items()) {
        std::size_t grid = m["strengthGrid"].size();
        for (const auto& [k, v] : m.items())
            if (k.size() > 4 && k.ends_with("Grid") && k != "strengthGrid") grid *= v.size();
        EXPECT_EQ(m["evaluations"].get<std::size_t>(), grid * fitWanted.size()) << key;
    }
    // Test-view tables average the test view only; the fitting views are listed apart.
    for (const auto& a : j["aggregate"]) EXPECT_EQ(a["views"].get<std::size_t>(), 3 - fitWanted.size()) << a["settings"];
    for (const auto& a : j["aggregateFitViews"]) EXPECT_EQ(a["views"].get<std::size_t>(), fitWanted.size()) << a["settings"];
    for (const auto& r : j["results"]) {
        EXPECT_EQ(r["use"] == "fit", fitWanted.count(r["view"].get<int>()) == 1) << r["view"];
        const auto& t = r["gpuMs"];
        ASSERT_TRUE(t["min"].is_number() && t["median"].is_number() && t["max"].is_number()) << t;
        EXPECT_LE(t["min"].get<double>(), t["median"].get<double>());
        EXPECT_LE(t["median"].get<double>(), t["max"].get<double>());
        EXPECT_TRUE(r["psnrSrgbVsLimit"].is_number());
        EXPECT_TRUE(r["limitPsnrSrgbBestT"].is_number());
        // The hybrid says what share of its rays went to the BVH; the others count none.
        if (r["method"].get<std::string>().starts_with("hybrid")) {
            ASSERT_TRUE(r["bvhRayShare"].is_number()) << r["settings"];
            EXPECT_GT(r["bvhRayShare"].get<double>(), 0.0);
            EXPECT_LE(r["bvhRayShare"].get<double>(), 1.0);
        } else {
            EXPECT_TRUE(r["bvhRayShare"].is_null()) << r["method"];
        }
    }
    // Every view has its screen-space limit: T = infinity and one value per thickness.
    for (const auto& v : j["views"])
        for (const auto& ref : v["references"]) {
            EXPECT_TRUE(ref["limit"]["psnrSrgbInfinite"].is_number());
            EXPECT_EQ(ref["limit"]["psnrSrgb"].size(), ref["limit"]["thicknessFactors"].size());
        }
    EXPECT_EQ(j["fittedDefaults"]["cases"].size(), rtgi::ao::techniqueCases().size());
    // The temporal table's moving camera: a value for every method after the pan.
    ASSERT_TRUE(j["temporal"].contains("pan"));
    EXPECT_EQ(j["temporal"]["pan"]["frames"], 60);
    for (const auto& c : rtgi::ao::techniqueCases()) EXPECT_TRUE(j["temporal"]["pan"]["methods"][c.key].is_number()) << c.key;
    EXPECT_TRUE(std::filesystem::exists(out / "fitted-defaults.json"));

    auto in = OIIO::ImageInput::open((out / "tradeoff.png").string());
    ASSERT_TRUE(in) << "tradeoff.png does not load";
    EXPECT_GT(in->spec().width, 100);
    EXPECT_EQ(in->spec().nchannels, 3);
    std::vector<unsigned char> px(std::size_t(in->spec().width) * std::size_t(in->spec().height) * 3);
    EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    in->close();

    std::ifstream md(out / "tradeoff.md");
    const std::string text((std::istreambuf_iterator<char>(md)), {});
    for (const char* piece : {"| scene | view | use | method | settings | ms (min–max) |", "|---|", "## Fit", "## Screen-space limit per view",
                              "limit dB (T∞ / best T)", "method vs limit dB", "## Temporal", "after the pan |", "## Fitting views", "## Fitted values into the code",
                              "| cornell | 2 | test |"})
        EXPECT_NE(text.find(piece), std::string::npos) << piece;
    // The plot's own record of what it drew: title, axis labels with units, every method in the legend.
    std::ifstream labels(out / "tradeoff-plot-labels.txt");
    const std::string drawn((std::istreambuf_iterator<char>(labels)), {});
    for (std::string piece : {"AO error against GPU time", "(ms, log scale)", "(dB)", "Pareto front", "screen-space limit, best T",
                              "screen-space limit, T = inf"})
        EXPECT_NE(drawn.find(piece), std::string::npos) << piece;
    for (const auto& c : rtgi::ao::techniqueCases()) EXPECT_NE(drawn.find(" " + c.key + "\n"), std::string::npos) << c.key;
    EXPECT_TRUE(std::filesystem::exists(out / "heatmaps" / "cornell-v0-ssao.png"));

    // The same run again against the first as its baseline (--baseline): every measurement is
    // found in both and none moved, as the frames are rendered the same way each time.
    const std::filesystem::path again = out.string() + "-again";
    std::filesystem::remove_all(again);
    const std::string cmd2 = "\"" + rtgi::test::tradeoffPath() + "\" --quick --scenes cornell --size 64x64 --max-rays 256 --scenes-dir \"" +
                             rtgi::test::scenesDir().string() + "\" --cache \"" + (out / "cache").string() + "\" --baseline \"" +
                             (out / "tradeoff.json").string() + "\" --out \"" + again.string() + "\" 2> \"" + (again.string() + ".log") + "\"";
    ASSERT_EQ(std::system(cmd2.c_str()), 0) << "see " << again.string() << ".log";
    std::ifstream js2(again / "tradeoff.json");
    const nlohmann::json j2 = nlohmann::json::parse(js2);
    ASSERT_TRUE(j2.contains("baseline"));
    EXPECT_EQ(j2["baseline"]["matched"].get<std::size_t>(), j["results"].size() + j["targetResults"].size());
    EXPECT_EQ(j2["baseline"]["onlyHere"], 0);
    EXPECT_EQ(j2["baseline"]["onlyInBaseline"], 0);
    EXPECT_EQ(j2["baseline"]["unchanged"], j2["baseline"]["matched"]) << j2["baseline"].dump(1);
    std::ifstream md2(again / "tradeoff.md");
    const std::string text2((std::istreambuf_iterator<char>(md2)), {});
    EXPECT_NE(text2.find("## Against the baseline"), std::string::npos);
    EXPECT_NE(text2.find("No measurement is less accurate than in the baseline."), std::string::npos);
}

// --layers-only: every view's limit with one layer, a second layer, a guard band and both,
// in layers.md, and nothing timed (no tradeoff.md).
TEST(TradeoffSmoke, LayersOnlyWritesTheLayerStudy) {
    if (!rtgi::test::sceneFile("cornell-box/CornellBox-Original.obj")) RTGI_SKIP_MISSING() << "no Cornell box in the scenes folder";
    const std::filesystem::path out = rtgi::test::outputDir("tradeoff-layers");
    std::filesystem::remove_all(out);
    const std::string cmd = "\"" + rtgi::test::tradeoffPath() + "\" --layers-only --scenes cornell --size 64x64 --max-rays 256 --scenes-dir \"" +
                            rtgi::test::scenesDir().string() + "\" --out \"" + out.string() + "\" 2> \"" + (out.string() + ".log") + "\"";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
    EXPECT_FALSE(std::filesystem::exists(out / "tradeoff.md"));
    std::ifstream md(out / "layers.md");
    const std::string text((std::istreambuf_iterator<char>(md)), {});
    EXPECT_NE(text.find("| scene | view | use | one layer | two layers | one layer + band | two layers + band |"), std::string::npos) << text;
    for (const char* row : {"| cornell | 0 | fit |", "| cornell | 1 | fit |", "| cornell | 2 | test |", "| mean | | test |"})
        EXPECT_NE(text.find(row), std::string::npos) << row << "\n" << text;
    EXPECT_EQ(text.find("nan"), std::string::npos) << text;
}

} // namespace
