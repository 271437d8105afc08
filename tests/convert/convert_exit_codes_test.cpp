// rtgi-convert as a user runs it: exit codes and the --info --json object.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "TestData.h"

namespace {
struct Run { int rc; std::string out; };
Run run(const std::string& args) {
    std::string cmd = rtgi::test::convertPath() + " " + args + " 2>&1";
    Run r{0, {}};
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return {-1, {}};
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
    int st = pclose(p);
    r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return r;
}
} // namespace

TEST(ConvertTool, ExitCodesAndJson) {
    EXPECT_EQ(run("").rc, 2);
    EXPECT_EQ(run("--bogus").rc, 2);
    auto h = run("--help");
    EXPECT_EQ(h.rc, 0);
    EXPECT_NE(h.out.find("--info"), std::string::npos);
    auto dir = rtgi::test::outputDir("convert");
    { std::ofstream f(dir / "t.obj"); f << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"; }
    { std::ofstream f(dir / "bad.obj"); f << "v 0 0 0\nf 1 2 3\n"; }
    // Options in any order; stdout is one valid JSON object (stderr is empty here).
    for (const std::string& args : {"--info " + (dir / "t.obj").string() + " --json",
                                    "--json --info " + (dir / "t.obj").string()}) {
        auto j = run(args);
        ASSERT_EQ(j.rc, 0) << j.out;
        const auto info = nlohmann::json::parse(j.out, nullptr, false);
        ASSERT_TRUE(info.is_object()) << "not valid JSON: " << j.out;
        EXPECT_EQ(info.value("format", ""), "obj") << j.out;
        EXPECT_EQ(info.value("meshes", -1), 1) << j.out;
        EXPECT_EQ(info.value("triangles", -1), 1) << j.out;
        EXPECT_EQ(info.value("vertices", -1), 3) << j.out;
        EXPECT_EQ(info.value("materials", -1), 0) << j.out;
        EXPECT_EQ(info.value("frames", -1), 1) << j.out;
        EXPECT_EQ(info["animations"], nlohmann::json::array()) << j.out;
        EXPECT_EQ(info["bounds"], nlohmann::json::parse(R"({"min": [0, 0, 0], "max": [1, 1, 0]})")) << j.out;
    }
    auto bad = run("--info " + (dir / "bad.obj").string());
    EXPECT_EQ(bad.rc, 1);
    EXPECT_NE(bad.out.find("bad.obj: line 2"), std::string::npos) << bad.out;
    EXPECT_EQ(run("--info /nonexistent.obj").rc, 1);
}
