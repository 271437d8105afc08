// rtgi-tradeoff --backend vulkan measures what --backend gl measures: the same quick run on
// the small Cornell views on both backends (one process each) gives the same measurements,
// each within a quarter of a dB of GL's, and the report names the backend it ran on. The
// reference and the limits are the CPU's, so what differs is only the GPU's pictures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>

#include <nlohmann/json.hpp>

#include "TestData.h"

namespace {

nlohmann::json quickRun(const std::string& backend) {
    const std::filesystem::path out = rtgi::test::outputDir("tradeoff-" + backend);
    std::filesystem::remove_all(out);
    const std::string cmd = "\"" + rtgi::test::tradeoffPath() + "\" --quick --scenes cornell --size 32x32 --max-rays 256 --frames 1 --warmup 0" +
                            " --backend " + backend + " --scenes-dir \"" + rtgi::test::scenesDir().string() + "\" --out \"" +
                            out.string() + "\" 2> \"" + out.string() + ".log\"";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "see " << out.string() << ".log";
    std::ifstream js(out / "tradeoff.json");
    return js ? nlohmann::json::parse(js) : nlohmann::json();
}

TEST(TradeoffBackends, VulkanMeasuresWhatGLMeasures) {
    if (!rtgi::test::sceneFile("cornell-box/CornellBox-Original.obj")) RTGI_SKIP_MISSING() << "no Cornell box in the scenes folder";
    const nlohmann::json gl = quickRun("gl"), vk = quickRun("vulkan");
    ASSERT_TRUE(gl.contains("results") && vk.contains("results"));
    EXPECT_NE(gl["machine"]["renderer"].get<std::string>().find("OpenGL"), std::string::npos);
    EXPECT_NE(vk["machine"]["renderer"].get<std::string>().find("Vulkan"), std::string::npos);
    std::map<std::string, double> byGl;
    for (const auto& r : gl["results"])
        byGl[std::to_string(r["view"].get<int>()) + " " + r["method"].get<std::string>() + " " + r["settings"].get<std::string>()] =
            r["metrics"]["psnrSrgbVisibility"].get<double>();
    ASSERT_EQ(vk["results"].size(), byGl.size());
    double worst = 0;
    for (const auto& r : vk["results"]) {
        const std::string key = std::to_string(r["view"].get<int>()) + " " + r["method"].get<std::string>() + " " +
                                r["settings"].get<std::string>();
        ASSERT_TRUE(byGl.count(key)) << key << " measured on Vulkan only";
        const double d = std::abs(r["metrics"]["psnrSrgbVisibility"].get<double>() - byGl[key]);
        EXPECT_LT(d, 0.25) << key;
        worst = std::max(worst, d);
    }
    std::printf("[ info     ] %zu measurements, largest difference %.3f dB\n", byGl.size(), worst);
}

} // namespace
