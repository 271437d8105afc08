// The whole sweep on one small Cornell-box view: the three files exist and are well formed.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "TestData.h"

namespace {

TEST(TradeoffSmoke, QuickCornellRunWritesMarkdownJsonAndPng) {
    if (!rtgi::test::sceneFile("cornell-box/CornellBox-Original.obj")) RTGI_SKIP_MISSING() << "no Cornell box in the scenes folder";
    const std::filesystem::path out = rtgi::test::outputDir("tradeoff-smoke");
    std::filesystem::remove_all(out);
    const std::string cmd = std::string("\"") + RTGI_TRADEOFF_EXE + "\" --quick --scenes cornell --views 1 --size 64x64 --max-rays 256 --scenes-dir \"" +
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
    EXPECT_EQ(methods.size(), 5u);

    auto in = OIIO::ImageInput::open((out / "tradeoff.png").string());
    ASSERT_TRUE(in) << "tradeoff.png does not load";
    EXPECT_GT(in->spec().width, 100);
    EXPECT_EQ(in->spec().nchannels, 3);
    std::vector<unsigned char> px(std::size_t(in->spec().width) * std::size_t(in->spec().height) * 3);
    EXPECT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
    in->close();

    std::ifstream md(out / "tradeoff.md");
    const std::string text((std::istreambuf_iterator<char>(md)), {});
    EXPECT_NE(text.find("| scene | view | method | settings | ms |"), std::string::npos);
    EXPECT_NE(text.find("|---|"), std::string::npos);
    EXPECT_NE(text.find("## Fit"), std::string::npos);
    EXPECT_TRUE(std::filesystem::exists(out / "heatmaps" / "cornell-v0-ssao.png"));
}

} // namespace
