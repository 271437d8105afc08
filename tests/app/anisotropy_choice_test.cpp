// The demo's anisotropic filtering (apps/demo/AnisotropyProbe.h): the choice from measured
// costs, and a demo run that starts with the level its own measurement picks.
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "AnisotropyProbe.h"
#include "RunProgram.h"
#include "TestPaths.h"

namespace rtgi::test {
namespace {

using demo::AnisotropyCost;
using demo::chooseAnisotropy;
using demo::kAnisotropyBudgetMs;

AnisotropyCost measured(double offMs, double fourMs, std::uint32_t frame = 256) {
    return {.offMs = offMs, .fourMs = fourMs, .measured = true, .width = frame, .height = frame,
            .probeWidth = 256, .probeHeight = 256};
}

TEST(AnisotropyChoice, KeepsFourWhenItIsCheap) {
    EXPECT_EQ(chooseAnisotropy(measured(0.02, 0.03)), 4u);            // a GPU: hundredths of a ms
    EXPECT_EQ(chooseAnisotropy(measured(3.0, 3.0 + kAnisotropyBudgetMs)), 4u);   // the budget itself
    EXPECT_EQ(chooseAnisotropy(measured(3.0, 2.5)), 4u);              // timer noise the other way
}

TEST(AnisotropyChoice, TurnsItOffWhenItCostsMoreThanTheBudget) {
    EXPECT_EQ(chooseAnisotropy(measured(4.1, 12.6)), 1u);             // llvmpipe at 512x512
    EXPECT_EQ(chooseAnisotropy(measured(3.0, 3.0 + kAnisotropyBudgetMs + 0.01)), 1u);
}

TEST(AnisotropyChoice, ScalesTheProbeToTheFramesPixels) {
    // 0.5 ms more on the 256x256 probe is 2 ms more on a 512x512 frame: over the budget.
    EXPECT_EQ(chooseAnisotropy(measured(1.0, 1.5, 256)), 4u);
    EXPECT_NEAR(measured(1.0, 1.5, 512).extraMs(), 2.0, 1e-9);
    EXPECT_EQ(chooseAnisotropy(measured(1.0, 1.5, 512)), 1u);
}

TEST(AnisotropyChoice, UnmeasuredKeepsTheSceneManagersDefault) {
    EXPECT_EQ(chooseAnisotropy({}), 4u);
    EXPECT_EQ(chooseAnisotropy(measured(NAN, 2.0)), 4u);
}

TEST(AnisotropyChoice, DemoStartsWithTheLevelItsMeasurementPicks) {
    const auto r = runProgram(rtgi::test::demoPath(), {"--headless", "--size", "512x512", "--frames", "2"});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::smatch m;
    // The level printed is the scene manager's after the choice (CApp::chooseMaterialAnisotropy).
    ASSERT_TRUE(std::regex_search(r.output, m, std::regex(R"(anisotropic filtering (\d+)x \(4x adds (-?[0-9.]+) ms a frame )"
                                                          R"(at 512x512; probe at 256x256: ([0-9.]+) against ([0-9.]+) ms)")))
        << "no measured anisotropy line:\n" << r.output;
    const AnisotropyCost cost = measured(std::stod(m[3].str()), std::stod(m[4].str()), 512);
    EXPECT_NEAR(cost.extraMs(), std::stod(m[2].str()), 0.045);   // the printed times are rounded to 0.01
    EXPECT_EQ(std::stoul(m[1].str()), chooseAnisotropy(cost)) << m[0];
    EXPECT_GT(cost.offMs, 0.0);
}

} // namespace
} // namespace rtgi::test
