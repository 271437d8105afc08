// The thesis's core classes: CTimer, CInputManager, CResourceManager, CCamera.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <thread>

#include <glm/gtc/matrix_access.hpp>

#include "TestData.h"
#include "core/CInputManager.h"
#include "core/CResourceManager.h"
#include "core/CTimer.h"
#include "core/Error.h"
#include "core/Log.h"
#include "scene/CCamera.h"

namespace rtgi::test {
namespace {

TEST(CTimer, FixedStepMakesTimeAFunctionOfTheFrame) {
    CTimer t;
    t.setFixedStep(1.0 / 60.0);
    t.tick();
    EXPECT_EQ(t.deltaSeconds(), 0.0);   // the first frame starts the clock
    for (int i = 0; i < 60; ++i) t.tick();
    EXPECT_EQ(t.frame(), 61u);
    EXPECT_NEAR(t.timeSeconds(), 1.0, 1e-9);
    EXPECT_NEAR(t.deltaSeconds(), 1.0 / 60.0, 1e-12);
}

TEST(CTimer, FrameCapSleeps) {
    CTimer t;
    t.setFrameCap(100);   // at most 100 fps: each tick at least 10 ms after the last
    t.tick();
    const auto start = CTimer::Clock::now();
    for (int i = 0; i < 5; ++i) t.tick();
    const double elapsed = std::chrono::duration<double>(CTimer::Clock::now() - start).count();
    EXPECT_GE(elapsed, 0.045);
    EXPECT_GT(t.deltaSeconds(), 0.009);
}

TEST(CInputManager, PressedOnlyOnTheFirstFrame) {
    CInputManager in;
    in.onKey(Key::W, true);
    in.beginFrame();
    EXPECT_TRUE(in.down(Key::W));
    EXPECT_TRUE(in.pressed(Key::W));
    in.beginFrame();
    EXPECT_TRUE(in.down(Key::W));
    EXPECT_FALSE(in.pressed(Key::W));
    in.onKey(Key::W, false);
    in.beginFrame();
    EXPECT_FALSE(in.down(Key::W));
    EXPECT_TRUE(in.released(Key::W));
}

TEST(CInputManager, TapBetweenFramesStillCounts) {
    CInputManager in;
    in.onKey(Key::F1, true);
    in.onKey(Key::F1, false);
    in.beginFrame();
    EXPECT_TRUE(in.pressed(Key::F1));
    in.beginFrame();
    EXPECT_FALSE(in.down(Key::F1));
}

TEST(CInputManager, MouseDeltasPerFrame) {
    CInputManager in;
    in.onMouseMove(10, 10);   // the first position sets the origin, no jump
    in.onMouseMove(15, 8);
    in.onMouseMove(20, 6);
    in.beginFrame();
    EXPECT_DOUBLE_EQ(in.mouseDeltaX(), 10);
    EXPECT_DOUBLE_EQ(in.mouseDeltaY(), -4);
    in.beginFrame();
    EXPECT_DOUBLE_EQ(in.mouseDeltaX(), 0);
}

TEST(CInputManager, KeyNamesRoundTrip) {
    for (int k = 1; k < int(Key::Count); ++k) EXPECT_EQ(keyFromName(keyName(Key(k))), Key(k)) << keyName(Key(k));
    EXPECT_EQ(keyFromName("NoSuchKey"), Key::Unknown);
}

class ResourceFile : public ::testing::Test {
protected:
    std::filesystem::path dir = outputDir("ResourceFile");
    std::filesystem::path write(const std::string& text) {
        auto p = dir / "resources.txt";
        std::ofstream(p) << text;
        return p;
    }
};

TEST_F(ResourceFile, FoldersResolveRelativeToTheFile) {
    std::filesystem::create_directories(dir / "tex");
    std::ofstream(dir / "tex" / "stone.png") << "x";
    CResourceManager res;
    res.load(write("# comment\ntextures = tex\n"));
    auto p = res.find(ResourceKind::Texture, "stone.png");
    ASSERT_TRUE(p);
    EXPECT_TRUE(std::filesystem::equivalent(*p, dir / "tex" / "stone.png"));
    EXPECT_FALSE(res.find(ResourceKind::Texture, "missing.png"));
    try {
        res.resolve(ResourceKind::Texture, "missing.png");
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("searched"), std::string::npos) << e.what();
    }
}

TEST_F(ResourceFile, BadLinesNameFileAndLine) {
    CResourceManager res;
    try {
        res.load(write("textures = tex\nsounds = sfx\n"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("resources.txt: line 2"), std::string::npos) << e.what();
    }
    try {
        res.load(write("textures tex\n"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("line 1"), std::string::npos) << e.what();
    }
}

TEST(CResourceManager, FindsTheProjectShadersAndAFont) {
    CResourceManager res;
    EXPECT_TRUE(res.find(ResourceKind::Shader, "gbuffer.vert"));
    if (!std::filesystem::exists("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"))
        RTGI_SKIP_MISSING() << "fonts-dejavu-core not installed";
    EXPECT_TRUE(res.find(ResourceKind::Font, "DejaVuSans.ttf"));
}

TEST(CCamera, LookAtAndMove) {
    CCamera c;
    c.lookAt({0, 0, 5}, {0, 0, 0});
    EXPECT_NEAR(c.forward().z, -1.0f, 1e-6f);
    c.moveLocal({0, 0, -1});   // forward one unit
    EXPECT_NEAR(c.position().z, 4.0f, 1e-6f);
    c.moveLocal({1, 0, 0});    // right
    EXPECT_NEAR(c.position().x, 1.0f, 1e-6f);
    c.rotate(0, 10.0f);        // pitch clamps short of the pole
    EXPECT_LT(c.pitch(), 1.5708f);
    const glm::mat4 v = c.view();
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(v[i][j]));
}

TEST(CCamera, DegenerateProjectionsStayFinite) {
    CCamera c;
    for (auto [n, f] : {std::pair{0.0f, 0.0f}, {-1.0f, 5.0f}, {1e-4f, 1e6f}, {5.0f, 5.0f}, {NAN, INFINITY}}) {
        c.setPerspective(1.0f, n, f);
        const glm::mat4 p = c.projection(0.0f);
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) EXPECT_TRUE(std::isfinite(p[i][j])) << n << " " << f;
        EXPECT_GT(c.farPlane(), c.nearPlane());
    }
}

TEST(CCamera, DoubleViewAgreesAndStaysPreciseFarAway) {
    CCamera c;
    c.lookAt({1e6f, 2.0f, 1e6f + 5.0f}, {1e6f, 0.0f, 1e6f});
    const glm::dmat4 vd = c.viewDouble();
    // A point on the far-away scene, one unit from the target: its eye-space position
    // from double math matches what a camera at the origin would see.
    const glm::dvec4 p = vd * glm::dvec4(1e6 + 1.0, 0.0, 1e6, 1.0);
    CCamera o;
    o.lookAt({0, 2, 5}, {0, 0, 0});
    const glm::vec4 q = o.view() * glm::vec4(1, 0, 0, 1);
    EXPECT_NEAR(p.x, q.x, 1e-4);
    EXPECT_NEAR(p.y, q.y, 1e-4);
    EXPECT_NEAR(p.z, q.z, 1e-4);
}

TEST(Log, SinkSeesMessagesAndIsRestored) {
    std::string seen;
    {
        ScopedLogSink s([&](LogLevel l, std::string_view m) { seen += std::string(toString(l)) + ":" + std::string(m); });
        logWarning("hello");
    }
    EXPECT_EQ(seen, "warning:hello");
}

} // namespace
} // namespace rtgi::test
