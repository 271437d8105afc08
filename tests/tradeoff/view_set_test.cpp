// The views file's split: at least three test views, a scene the fit never sees, fitting
// views in more than one scene; bad files are errors naming the file and the view.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestData.h"
#include "ViewSet.h"
#include "core/Error.h"

namespace rtgi::tradeoff {
namespace {

TEST(TradeoffViewSet, SplitHoldsOutViewsAndAScene) {
    const ViewSet set = loadViewSet(rtgi::test::sourceDir() / "apps/tradeoff/views.json");
    int test = 0, fitScenes = 0, unseenScenes = 0;
    for (const SceneDef& s : set.scenes) {
        int fit = 0;
        for (const auto& v : s.views) fit += v.fit, test += !v.fit;
        fitScenes += fit > 0;
        unseenScenes += fit == 0;
    }
    EXPECT_GE(test, 3);
    EXPECT_GE(unseenScenes, 1);
    EXPECT_GE(fitScenes, 2);
    EXPECT_FALSE(set.splitReason.empty());
}

TEST(TradeoffViewSet, BadUseNamesFileAndView) {
    const std::filesystem::path file = test::outputDir("tradeoff-views") / "views.json";
    {
        std::ofstream out(file);
        out << R"({"radiusFractions": [0.05], "scenes": [{"name": "box", "file": "b.obj",
                   "views": [{"use": "fit", "eye": [0, 0, 1], "target": [0, 0, 0]}, {"use": "train", "eye": [0, 0, 1], "target": [0, 0, 0]}]}]})";
    }
    try {
        loadViewSet(file);
        FAIL() << "no error";
    } catch (const Error& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find(file.string()), std::string::npos) << m;
        EXPECT_NE(m.find("box view 1"), std::string::npos) << m;
        EXPECT_NE(m.find("train"), std::string::npos) << m;
    }
}

} // namespace
} // namespace rtgi::tradeoff
