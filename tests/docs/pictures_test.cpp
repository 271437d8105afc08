// ./run.sh pictures, run small: scripts/pictures.sh at 96x64 into the build's test output
// (never docs/images or README.md). Every picture it announces is there, is a PNG of its
// tiles side by side at the size asked for, and every row measured against the reference has
// a finite PSNR in its caption.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>

#include "ImageCompare.h"
#include "RunProgram.h"
#include "TextFile.h"
#include "TestData.h"

namespace rtgi::test {
namespace {

namespace fs = std::filesystem;

TEST(Pictures, ASmallRunAnnouncesReadablePicturesWithFinitePsnr) {
    RTGI_REQUIRE_SCENE(sponza, "sponza/sponza.obj");
    RTGI_REQUIRE_SCENE(sibenik, "sibenik/sibenik.obj");
    const ProgramResult tools = runProgram("/bin/sh", {"-c", "command -v oiiotool && command -v pngquant"});
    if (tools.exitCode != 0) RTGI_SKIP_MISSING() << "oiiotool or pngquant not installed (packages.txt)";

    const int w = 96, h = 64;
    const fs::path out = outputDir("Pictures") / "images";
    fs::remove_all(out);
    const std::string readme = readTextFile(sourceDir() / "README.md");
    const ProgramResult r = runProgram((sourceDir() / "scripts/pictures.sh").string(),
                                       {"--demo", demoPath(), "--out", out.string(), "--size", "96x64",
                                        "--data", scenesDir().string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(readTextFile(sourceDir() / "README.md"), readme) << "a run with --out rewrote README.md";

    // "picture FILE: T tiles of WxH, gap G: caption", a line a picture.
    static const std::regex announced(R"((?:^|\n)picture (\S+): (\d+) tiles of (\d+)x(\d+), gap (\d+): ([^\n]*))");
    static const std::regex psnr(R"(PSNR (\S+) dB)");
    const std::string md = readTextFile(out / "pictures.md");
    int pictures = 0, measured = 0, sponzaRows = 0, sibenikRows = 0;
    for (std::sregex_iterator i(r.output.begin(), r.output.end(), announced), end; i != end; ++i) {
        const std::smatch& m = *i;
        ++pictures;
        const fs::path file = m[1].str();
        const int tiles = std::stoi(m[2]), gap = std::stoi(m[5]);
        const std::string caption = m[6];
        EXPECT_EQ(file.parent_path(), out) << file;
        EXPECT_EQ(std::stoi(m[3]), w) << caption;
        EXPECT_EQ(std::stoi(m[4]), h) << caption;
        EXPECT_GE(tiles, 2) << caption;
        Image img;
        ASSERT_TRUE(loadPng(file, img)) << file << " is not a readable image\n" << r.output;
        std::ifstream png(file, std::ios::binary);
        char magic[8] = {};
        png.read(magic, 8);
        EXPECT_EQ(std::string(magic, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << file << " is not a PNG";
        // The pictures are committed: no path of the machine that made them (a tool's command
        // line in the metadata, say) goes with them.
        const std::string bytes = readTextFile(file);
        for (const std::string machinePath : {std::string("/tmp/"), out.string(), sourceDir().string()})
            EXPECT_EQ(bytes.find(machinePath), std::string::npos) << file << " carries the path " << machinePath;
        EXPECT_EQ(img.width, tiles * w + (tiles - 1) * gap) << file;
        EXPECT_EQ(img.height, h) << file;
        EXPECT_NE(md.find(file.filename().string()), std::string::npos) << "pictures.md does not show " << file;
        EXPECT_NE(md.find(caption), std::string::npos) << "pictures.md lacks the caption " << caption;
        if (tiles < 3) continue;   // final frame and AO alone: nothing measured
        std::smatch p;
        ASSERT_TRUE(std::regex_search(caption, p, psnr)) << "no PSNR in the caption of " << file << ": " << caption;
        const double db = std::strtod(p[1].str().c_str(), nullptr);
        EXPECT_TRUE(std::isfinite(db) && db > 0) << caption;
        ++measured;
        sponzaRows += caption.find("Sponza") != std::string::npos;
        sibenikRows += caption.find("Sibenik") != std::string::npos;
    }
    EXPECT_GE(pictures, 5) << r.output;
    EXPECT_GE(sponzaRows, 1) << r.output;
    EXPECT_GE(sibenikRows, 1) << r.output;
    EXPECT_EQ(measured + 1, pictures) << "every row but the built-in scene's is measured\n" << r.output;
}

} // namespace
} // namespace rtgi::test
