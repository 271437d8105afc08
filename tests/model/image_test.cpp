#include <gtest/gtest.h>

#include <fstream>

#include "TestData.h"
#include "core/Log.h"
#include "model/Image.h"
#include "model/TexturePaths.h"

using namespace rtgi;

TEST(Image, MissingIsFallbackWithWarning) {
    int warnings = 0;
    ScopedLogSink sink([&](LogLevel l, std::string_view) { warnings += l == LogLevel::Warning; });
    CImage img = loadImage("/nonexistent/texture.png");
    EXPECT_TRUE(img.fallback);
    EXPECT_EQ(img.width, 64);
    EXPECT_EQ(img.pixels.size(), 64u * 64u * 4u);
    EXPECT_EQ(img.pixels[0], 255);  // magenta corner
    EXPECT_EQ(img.pixels[1], 0);
    EXPECT_EQ(warnings, 1);
}

TEST(Image, BrokenIsFallback) {
    ScopedLogSink quiet([](LogLevel, std::string_view) {});
    auto p = test::outputDir("image") / "broken.png";
    { std::ofstream f(p, std::ios::binary); f << "\x89PNG\r\n\x1a\n garbage"; }
    EXPECT_TRUE(loadImage(p).fallback);
}

TEST(Image, RealFormats) {
    std::string absent;
    for (const char* f : {"/usr/share/assimp/models/MD2/faerie2.bmp", "/usr/share/assimp/models/3DS/test.png",
                          "/usr/share/assimp/models/3DS/IMAGE1.jpg"}) {
        auto p = test::systemFile(f);
        if (!p) {
            absent += std::string(" ") + f;
            continue;
        }
        CImage img = loadImage(*p);
        EXPECT_FALSE(img.fallback) << f;
        EXPECT_EQ(img.pixels.size(), std::size_t(img.width) * std::size_t(img.height) * 4u) << f;
    }
    if (!absent.empty()) RTGI_SKIP_MISSING() << "assimp-testmodels not installed:" << absent;
}

TEST(TexturePaths, CaseInsensitiveAndBackslashes) {
    auto dir = test::outputDir("texpaths");
    std::filesystem::create_directories(dir / "Sub");
    { std::ofstream f(dir / "Sub" / "Wall.jpg"); f << "x"; }
    EXPECT_EQ(resolveRelative(dir, "Sub/Wall.jpg"), dir / "Sub" / "Wall.jpg");
    EXPECT_EQ(resolveRelative(dir, "SUB\\WALL.JPG"), dir / "Sub" / "Wall.jpg");
    EXPECT_EQ(resolveRelative(dir, "C:\\Users\\x\\wall.JPG"), std::filesystem::path());
    EXPECT_EQ(resolveRelative(dir, "missing.png"), std::filesystem::path());
}
